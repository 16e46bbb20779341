# `nutate mc` (core/apps/mc, core/lib/api/mc_support.c): included from
# tests/meson.build with subdir('mc').  Suite 'mc'.

# tests/mc/crash_atmo.c, in a directory of its own (test_mc adds it to
# its context's search path).
mc_crash_plugin = shared_module('crash_atmo', 'crash_atmo.c',
  name_prefix: '',
  gnu_symbol_visibility: 'hidden',
  include_directories: [nutate_inc, include_directories('../plugins')],
  dependencies: [m_dep],
  install: false)
mc_test_env = {
  'NUTATE_PLUGIN_PATH': plugin_build_dir,
  'NUTATE_SOURCE_ROOT': meson.project_source_root(),
  'NUTATE_MC_TEST_PLUGINS': meson.current_build_dir(),
}
# The generator and the statistics: no flights.
foreach t : ['rng', 'stats']
  test('mc-' + t,
    executable('test_mc_' + t, 'test_mc_' + t + '.c',
      dependencies: [nutate_core_dep, cmocka_dep]),
    suite: 'mc')
endforeach
# nutate.h for applications that fly one model many times.
test('mc-support',
  executable('test_mc_support', 'test_mc_support.c',
    dependencies: [nutate_core_dep, cmocka_dep]),
  env: mc_test_env, depends: plugin_targets, suite: 'mc')
test('mc-campaign',
  executable('test_mc', 'test_mc.c',
    dependencies: [nutate_core_dep, cmocka_dep]),
  env: mc_test_env, depends: [plugin_targets, mc_crash_plugin], suite: 'mc',
  timeout: 300)
# mpirun -n 2 against a serial run; skipped (77) without -Dmpi=true.
test('mc-mpi',
  executable('test_mc_mpi', 'test_mc_mpi.c',
    c_args: get_option('mpi') ? ['-DNT_HAVE_MPI=1'] : [],
    dependencies: [cmocka_dep]),
  args: [nutate_exe.full_path()],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc',
  timeout: 300)
# A build without MPI under mpirun -n 2 refuses to fly; one rank flies.
test('mc-launcher', find_program('sh'),
  args: [files('launcher.sh'), nutate_exe,
         meson.project_source_root() / 'configs/mc/steep-low.ini',
         get_option('mpi').to_string()],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc')
# No file opened per run: openat, getdents64, readlink under strace -f
# for 20 and 200 runs; skipped (77) without strace.
test('mc-files',
  executable('test_mc_files', 'test_mc_files.c',
    dependencies: [cmocka_dep]),
  args: [nutate_exe.full_path()],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc',
  timeout: 300)
# Hostile text: a config name that would run commands under gnuplot,
# rows of mc.csv that --resume must refuse, the statistics of one
# impact (undefined, never nan).
test('mc-hostile',
  executable('test_mc_hostile', 'test_mc_hostile.c',
    dependencies: [cmocka_dep]),
  args: [nutate_exe.full_path()],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc',
  timeout: 300)
# nutate mc --replay I: run I alone, where mc.csv says it lands.
test('mc-replay', find_program('sh'),
  args: [files('replay.sh'), nutate_exe,
         meson.project_source_root() / 'configs/mc/steep-low.ini'],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc')
# nutate mc --keep: the trajectories of listed runs and of the worst.
test('mc-keep', find_program('sh'),
  args: [files('keep.sh'), nutate_exe,
         meson.project_source_root() / 'configs/mc/steep-low.ini'],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc')
# nutate sensitivity: derivatives, and the linear covariance against a
# campaign.
test('mc-sensitivity', find_program('sh'),
  args: [files('sensitivity.sh'), nutate_exe,
         meson.project_source_root() / 'configs/mc/steep-low.ini'],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc')
# The ablation plugin's parameters dispersed: sensitivity and mc.
test('mc-mass', find_program('sh'),
  args: [files('mass_dispersion.sh'), nutate_exe,
         meson.project_source_root() / 'configs/mc/ablation-steep-low.ini'],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc')
# nutate mc --until: a campaign that stops once its CEP90 is known to 2 %.
test('mc-until', find_program('sh'),
  args: [files('until.sh'), nutate_exe,
         meson.project_source_root() / 'configs/mc/steep-low.ini'],
  env: mc_test_env, depends: [nutate_exe, plugin_targets], suite: 'mc',
  timeout: 120)
