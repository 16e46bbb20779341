# Schedules, policies and error-controlled integrators (issue 4).
sched_env = {
  'NUTATE_PLUGIN_PATH': plugin_build_dir,
  'NUTATE_SOURCE_ROOT': meson.project_source_root(),
  'NUTATE_PROGRAM': nutate_exe.full_path(),
}
test('steppers', executable('test_steppers', 'test_steppers.c',
    dependencies: [nutate_core_dep, cmocka_dep], install: false),
  suite: 'unit')
test('schedules', executable('test_schedules', 'test_schedules.c', 'sched.c',
    dependencies: [nutate_core_dep, cmocka_dep], install: false),
  env: sched_env, depends: [plugin_targets, nutate_exe],
  suite: 'integration', timeout: 600)
