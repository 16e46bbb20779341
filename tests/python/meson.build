# The Python package (core/python, docs/python.md) under Debian's python3
# and pytest, suite 'python': one meson test per file, so that they run
# side by side.  The package is imported from the build tree with
# PYTHONPATH alone, as docs/python.md tells users to; NUTATE_LIBRARY and
# NUTATE_PLUGIN_PATH are emptied so that its own lookup is what is tested.
if not nutate_py_found
  subdir_done()
endif
if run_command(py, '-c', 'import pytest', check: false).returncode() != 0
  warning('python3-pytest is not installed: the python suite is skipped')
  subdir_done()
endif

# The compiler's layout of the structs that _lib.py mirrors.
python_layout = executable('python_layout', 'layout.c',
  include_directories: nutate_inc, install: false)

python_env = environment({
  'PYTHONPATH': nutate_py_dir,
  'PYTHONDONTWRITEBYTECODE': '1',
  'NUTATE_LIBRARY': '',
  'NUTATE_PLUGIN_PATH': '',
  'NUTATE_SOURCE_ROOT': meson.project_source_root(),
  'NUTATE_PROGRAM': nutate_exe.full_path(),
  'NUTATE_LAYOUT': python_layout.full_path(),
  'NUTATE_TEST_PLUGINS': test_plugin_dir,
  'MPLBACKEND': 'Agg',
})
# Under the sanitizers the library needs their runtimes loaded first;
# the interpreter's own allocations at exit are not leaks of ours.
sanitize = get_option('b_sanitize')
if sanitize != 'none'
  preload = []
  foreach rt : ['asan', 'ubsan']
    if sanitize.contains(rt == 'asan' ? 'address' : 'undefined')
      preload += run_command(cc, '-print-file-name=lib@0@.so'.format(rt),
        check: true).stdout().strip()
    endif
  endforeach
  python_env.set('LD_PRELOAD', ' '.join(preload))
  python_env.set('ASAN_OPTIONS', 'detect_leaks=0:abort_on_error=1')
endif
python_depends = [nutate_py_build, libnutate, libnutate_apps, plugin_targets,
  nutate_exe,
  test_plugin_targets,
  python_layout]

foreach name : ['layout', 'api', 'errors', 'trajectory', 'sweep', 'threads',
                'plot', 'docs', 'mc', 'locale']
  test('python-' + name, py,
    args: ['-m', 'pytest', '-q', '-p', 'no:cacheprovider',
           files('test_' + name + '.py')],
    env: python_env,
    depends: python_depends,
    suite: 'python',
    timeout: 300)
endforeach

# The worked example of docs/python.md, headless (MPLBACKEND=Agg; it draws
# on matplotlib's Agg canvas anyway): fails unless it reproduces the
# published row of the thesis study.
test('python-example', py,
  args: [meson.project_source_root() / 'docs/examples/python/study_row.py',
         '--output', meson.current_build_dir() / 'study-row', '--check'],
  env: python_env,
  depends: python_depends,
  suite: 'python',
  timeout: 300)

# The binding's cost against the C API (docs/performance.md, "Python"):
# `meson test -C build --benchmark python-binding`.
bench_fly = executable('bench_fly', 'bench_fly.c',
  dependencies: [libnutate_dep, m_dep], install: false)
bench_args = [files('bench_python.py'), '--driver', bench_fly,
  meson.project_source_root() / 'configs/thesis/steep-low.ini']
if find_program('valgrind', required: false).found()
  bench_args += '--instructions'
endif
benchmark('python-binding', py,
  args: bench_args,
  env: python_env,
  depends: python_depends + [bench_fly],
  timeout: 900)

# Model.fly against the flights inside `nutate mc` (docs/performance.md,
# "Python"): `meson test -C build --benchmark python-mc`.
benchmark('python-mc', py,
  args: [files('bench_mc.py'), '--program', nutate_exe,
         meson.project_source_root() / 'configs/mc/steep-low.ini'],
  env: python_env,
  depends: python_depends,
  timeout: 900)
