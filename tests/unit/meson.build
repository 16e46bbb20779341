# Unit tests (cmocka).  The core's modules come from the static library
# through nutate_core_dep; test_formulations sees the plugins only
# through the ABI; test_api sees the library only through nutate.h and
# libnutate.so.

thesis_config = meson.project_source_root() / 'configs/thesis/steep-low.ini'

foreach name : ['units', 'rotation', 'rk4', 'config', 'error', 'quote',
             'numtext', 'sha256', 'finite', 'suggest']
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies: unit_deps,
    install: false)
  test(name, exe,
    args: name == 'config' ? [thesis_config] : [],
    suite: 'unit')
endforeach

# The build's good plugins, by path, and the broken ones, by directory.
test_loader = executable('test_loader', 'test_loader.c',
  dependencies: unit_deps,
  install: false)
test('loader', test_loader,
  args: [test_plugin_dir] + plugin_targets,
  depends: test_plugin_targets,
  suite: 'plugins')

if plugin_files.has_key('angular-momentum') and \
   plugin_files.has_key('quaternion-rate') and \
   plugin_files.has_key('free-rigid-body')
  test_formulations = executable('test_formulations', 'test_formulations.c',
    include_directories: nutate_inc,
    dependencies: [cmocka_dep, dl_dep, m_dep],
    install: false)
  test('formulations', test_formulations,
    args: [plugin_files['quaternion'], plugin_files['angular-momentum'],
           plugin_files['quaternion-rate'], plugin_files['free-rigid-body']],
    suite: 'plugins',
    timeout: 120)
endif

# The public API, linked against the shared library alone (libnutate_dep):
# what nutate/nutate.h exports must be enough to embed nutate.  It flies
# the build's plugins and compares its files with the nutate program's.
test_api = executable('test_api', 'test_api.c',
  c_args: '-DNT_EXPECTED_VERSION="@0@"'.format(meson.project_version()),
  dependencies: [libnutate_dep, cmocka_dep, m_dep, dependency('threads')],
  install: false)
test('api', test_api,
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir,
        'NUTATE_TEST_PLUGINS': test_plugin_dir,
        'NUTATE_SOURCE_ROOT': meson.project_source_root(),
        'NUTATE_PROGRAM': nutate_exe.full_path()},
  depends: [plugin_targets, test_plugin_targets, nutate_exe],
  suite: 'unit',
  timeout: 120)

# The public API in a program whose locale writes a decimal comma, or
# that rounds upward: the same flight and files as in the C locale
# rounding to nearest.
test('call-scope', executable('test_call_scope', 'test_call_scope.c',
    dependencies: [libnutate_dep, cmocka_dep, m_dep, dependency('threads')],
    install: false),
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir,
        'NUTATE_SOURCE_ROOT': meson.project_source_root(),
        'NUTATE_TEST_PLUGINS': test_plugin_dir},
  depends: [plugin_targets, test_plugin_targets],
  suite: 'unit')

# The public headers from C++ (plugin.h and nutate.h are extern "C").
if have_cxx_plugin
  test('cxx-api', executable('test_cxx_api', 'test_cxx_api.cpp',
      dependencies: libnutate_dep,
      override_options: ['cpp_std=c++17'],
      install: false),
    suite: 'unit')
endif

# The same numbers through numtext.c built apart: its portable path, as
# a machine without SSE2 builds it (the x86-64 build writes the digits in
# vector lanes); and with the near path's margins (shortest.h) 2^50 times
# wider, so that about one number in a thousand goes back to the regular
# path, which must write the same text (with the build's margins, almost
# none does).
foreach variant : [['portable', '-U__SSE2__'],
                   ['margins', '-DNEAR_MARGIN=(UINT64_C(1)<<52)']]
  test('numtext-' + variant[0], executable('test_numtext_' + variant[0],
      'test_numtext.c', '../../core/lib/base/numtext.c',
      '../../core/lib/base/call_scope.c', pow10_table_h,
      c_args: variant[1],
      include_directories: [nutate_inc,
                            include_directories('../../core/lib/base')],
      dependencies: [cmocka_dep, m_dep],
      install: false),
    suite: 'unit')
endforeach
