# The splitting integrators (strang, yoshida) and the free-rigid-body
# formulation (issue 10): included from tests/meson.build.
#   torque-free  the closed-form free motion (torque_free.h) on its own
#   splitting    exactness, orders, the thesis corners within budget,
#                policies and plugins, the ABI 1.0/1.1 rules, the 1.10
#                layout against the same formulation without it
#   nesc-split   NESC cases 2 and 3 (the tumbling brick) flown with strang
# and a benchmark, `meson test -C build --benchmark splitting`: wall time
# and evaluations of strang against RK4 on the unmodified equations.
split_env = {
  'NUTATE_PLUGIN_PATH': plugin_build_dir,
  'NUTATE_SOURCE_ROOT': meson.project_source_root(),
}
split_inc = include_directories('../schedules', '../../plugins/formulation')
legacy_formulation = shared_module('legacy_formulation',
  'legacy_formulation.c',
  name_prefix: '',
  gnu_symbol_visibility: 'hidden',
  include_directories: nutate_inc,
  install: false)
# free-rigid-body built as a plugin of ABI 1.9 sees it (no state_layout):
# the core's own kicks and maps against the plugin's, bit for bit.
frb_1_9 = shared_module('free_rigid_body_1_9',
  '../../plugins/formulation/free_rigid_body.c',
  c_args: ['-DFREE_RIGID_BODY_AS_1_9'],
  name_prefix: '',
  gnu_symbol_visibility: 'hidden',
  include_directories: [nutate_inc, include_directories('../../plugins/formulation')],
  dependencies: [m_dep],
  install: false)
test('torque-free', executable('test_torque_free', 'test_torque_free.c',
    include_directories: [nutate_inc, split_inc], dependencies: [m_dep]),
  suite: 'unit')
test('splitting', executable('test_splitting', 'test_splitting.c',
    '../schedules/sched.c', include_directories: split_inc,
    dependencies: nutate_core_dep),
  args: [legacy_formulation, frb_1_9], env: split_env,
  depends: [plugin_targets, legacy_formulation, frb_1_9],
  suite: 'integration', timeout: 600)
test('nesc-split', executable('test_nesc_split', 'test_nesc_split.c',
    '../schedules/sched.c', include_directories: [split_inc, nesc_kit_inc],
    link_with: nesc_kit, dependencies: nutate_core_dep),
  args: [nesc_data_dir], env: split_env, depends: plugin_targets,
  suite: 'nesc', timeout: 600)
benchmark('splitting', executable('bench_splitting', 'bench_splitting.c',
    '../schedules/sched.c', include_directories: split_inc,
    dependencies: nutate_core_dep),
  args: ['20'], env: split_env, depends: plugin_targets, timeout: 600)
