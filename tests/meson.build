# Test suite: see tests/README.md.  Suites:
#   unit       core modules linked directly (units, rotation, rk4, config),
#              and the public API through libnutate.so alone (api)
#   plugins    plugin files through the ABI (loader, formulations)
#   catalogue  tests/bad: one `nutate run` of a broken config per case
# `meson test -C build --suite unit` runs one of them.

# Deliberately broken plugins, in <build>/tests/plugins.
subdir('plugins')   # test_plugin_targets, test_plugin_dir

unit_deps = [nutate_core_dep, cmocka_dep]
subdir('unit')

run_catalogue = executable('run_catalogue', 'tools/run_catalogue.c',
  install: false)
subdir('bad')
subdir('atmosphere')

subdir('integration')
# NASA's check-case data, in the repository (tests/data/nesc/README.md):
# handed to the nesc tests as their first argument.
nesc_data_dir = meson.current_source_dir() / 'data' / 'nesc'
subdir('nesc')
subdir('aero')
subdir('docs')
subdir('bench')
subdir('schedules')
subdir('splitting')
subdir('mass')      # suite mass: the mass plugins (ablation), the heat load
subdir('study')
subdir('mc')
subdir('regress')
subdir('fuzz')      # suite fuzz-regress: replays tests/fuzz/<target>/
subdir('runtime')   # suite runtime: disk full, file size limit, SIGINT/SIGTERM
subdir('cli')       # suite cli: --version, help, --help, did you mean
subdir('view')      # suite view: the 3-D replay's page (Chromium optional)
subdir('python')    # suite python: the Python package (core/python)
