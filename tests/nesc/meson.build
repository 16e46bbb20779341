# NASA's check cases (../shared/nesc) as a test suite.
test('nesc', executable('test_nesc', 'test_nesc.c',
    link_with: fly_lib, dependencies: nutate_core_dep,
    include_directories: include_directories('../integration')),
  env: test_env, depends: plugin_targets, suite: 'nesc', timeout: 600)
