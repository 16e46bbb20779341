# Integration tests: the thesis model flown end to end through the core
# library (and the nutate program), against the spec's reference.
fly_lib = static_library('nutate-test-fly', 'fly.c',
  dependencies: nutate_core_dep)
test_env = {
  'NUTATE_PLUGIN_PATH': plugin_build_dir,
  'NUTATE_SOURCE_ROOT': meson.project_source_root(),
  'NUTATE_PROGRAM': nutate_exe.full_path(),
}
test('thesis', executable('test_thesis', 'test_thesis.c',
    link_with: fly_lib, dependencies: [nutate_core_dep, cmocka_dep]),
  env: test_env, depends: [plugin_targets, nutate_exe],
  suite: 'integration', timeout: 600)
