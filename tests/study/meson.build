# `nutate study` and the batch module it runs on (core/src/study.c,
# batch.c): included from tests/meson.build with subdir('study').
study_test_env = {
  'NUTATE_PLUGIN_PATH': plugin_build_dir,
  'NUTATE_SOURCE_ROOT': meson.project_source_root(),
}
foreach t : ['batch', 'study']
  test('study-' + t,
    executable('test_' + t, 'test_' + t + '.c',
      dependencies: [nutate_core_dep, cmocka_dep]),
    env: study_test_env, depends: plugin_targets, suite: 'study',
    timeout: 300)
endforeach
