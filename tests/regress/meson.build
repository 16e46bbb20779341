# `nutate regress` (core/apps/regress/, docs/regression.md): included from
# tests/meson.build with subdir('regress').  Suite `regress`:
#   regress      tests/regress/small.ini against tests/regress/baselines/small
#   regress-support  nutate_doc_section_line() (core/lib/api/regress_support.c)
#   regress-all  CI: configs/regress/all.ini (every shipped plugin of every
#                kind on the thesis corners) against configs/regress/baselines/all
#   regress-mass CI: configs/regress/mass.ini (the mass plugins on the
#                ablating corners) against configs/regress/baselines/mass
regress_env = {
  'NUTATE_PLUGIN_PATH': plugin_build_dir,
  'NUTATE_SOURCE_ROOT': meson.project_source_root(),
}
test('regress',
  executable('test_regress', 'test_regress.c',
    dependencies: [nutate_core_dep, cmocka_dep]),
  env: regress_env, depends: plugin_targets, suite: 'regress',
  timeout: 300)
test('regress-all', nutate_exe,
  args: ['regress', meson.project_source_root() / 'configs/regress/all.ini'],
  env: regress_env, depends: plugin_targets, suite: 'regress',
  timeout: 600)
test('regress-mass', nutate_exe,
  args: ['regress', meson.project_source_root() / 'configs/regress/mass.ini'],
  env: regress_env, depends: plugin_targets, suite: 'regress',
  timeout: 600)
test('regress-support',
  executable('test_regress_support', 'test_regress_support.c',
    dependencies: [nutate_core_dep, cmocka_dep]),
  suite: 'regress')
