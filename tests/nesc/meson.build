# NASA's check cases (../shared/nesc) as a test suite.  nesc_kit reads the
# kit's data and compares with it; tests/splitting uses it too.
nesc_kit = static_library('nesc-kit', 'nesc_kit.c',
  dependencies: nutate_core_dep)
nesc_kit_inc = include_directories('.')
test('nesc', executable('test_nesc', 'test_nesc.c',
    link_with: [fly_lib, nesc_kit], dependencies: nutate_core_dep,
    include_directories: include_directories('../integration')),
  env: test_env, depends: plugin_targets, suite: 'nesc', timeout: 600)

# [output] columns = nesc, through the nutate program: the header of the
# kit's sim_05 files and its values at t = 30 s (case 06).
test('nesc-columns', executable('test_nesc_columns', 'test_nesc_columns.c',
    dependencies: m_dep),
  env: test_env, depends: [plugin_targets, nutate_exe], suite: 'nesc')
