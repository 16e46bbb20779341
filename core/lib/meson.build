# libnutate: the engine.  One folder a layer; each header sits beside its
# source.  Only nutate/nutate.h (NUTATE_API) is exported from the shared
# library; the static one serves the unit tests, which reach inside.
# The powers of ten the shortest digits multiply by, computed at build
# time with exact integers.
pow10_table_h = custom_target('pow10_table',
  input: 'base/pow10_table.py',
  output: 'pow10_table.h',
  command: [import('python').find_installation(), '@INPUT@', '@OUTPUT@'])
lib_sources = files(
  'base/call_scope.c', 'base/error.c', 'base/files.c', 'base/finite.c',
  'base/numtext.c', 'base/sha256.c', 'base/suggest.c', 'base/units.c',
  'config/ini_file.c', 'config/config.c', 'config/settings.c',
  'config/output_columns.c',
  'plugins/loader.c', 'plugins/file_cache.c',
  'model/model.c', 'model/model_change.c', 'model/provenance.c',
  'model/section_plugin.c',
  'physics/body.c', 'physics/earth.c', 'physics/physics.c',
  'integrators/integrator.c', 'integrators/rk4.c', 'integrators/dopri5.c',
  'integrators/dop853.c', 'integrators/control.c',
  'integrators/splitting.c',
  'flight/simulation.c', 'flight/evaluation.c', 'flight/events.c', 'flight/output.c', 'flight/quote.c',
  'api/context.c', 'api/document.c', 'api/model_api.c',
  'api/regress_support.c', 'api/mc_support.c',
)
lib_inc = include_directories('base', 'config', 'plugins', 'model',
  'physics', 'integrators', 'flight', 'api', '../include')
lib_args = ['-DNT_PLUGIN_INSTALL_DIR="@0@"'.format(
    get_option('prefix') / plugin_install_dir),
  '-DNT_VERSION="@0@"'.format(meson.project_version())]
lib_deps = [inih_dep, dl_dep, m_dep, dependency('threads')]

libnutate_both = both_libraries('nutate', lib_sources, pow10_table_h,
  include_directories: lib_inc,
  c_args: lib_args,
  gnu_symbol_visibility: 'hidden',
  dependencies: lib_deps,
  version: meson.project_version(),
  soversion: '0',
  install: true)
libnutate = libnutate_both.get_shared_lib()

# What embedders, the applications and the program see: nutate.h only.
libnutate_dep = declare_dependency(link_with: libnutate,
  include_directories: include_directories('../include'))
# The unit tests: every internal header, the static library.
nutate_lib_internal_dep = declare_dependency(
  link_with: libnutate_both.get_static_lib(),
  include_directories: lib_inc,
  dependencies: lib_deps)
