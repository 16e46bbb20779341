# The `table` aero plugin (plugins/aero/table.c): interpolation, clamping,
# outside = error, every malformed table of bad_*.csv, and NESC case 06
# flown from cd01.csv against the constant plugin.  It runs in this
# directory, so that the tables are found by their relative names.
if plugin_files.has_key('table')
  test('table', executable('test_table', 'test_table.c',
      link_with: fly_lib,
      dependencies: [nutate_core_dep, cmocka_dep],
      include_directories: include_directories('../integration'),
      install: false),
    env: test_env,
    workdir: meson.current_source_dir(),
    depends: plugin_targets,
    suite: 'aero')
endif
