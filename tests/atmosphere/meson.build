# The atmosphere plugins.  test_us1976 drives build/plugins/us1976.so
# through the ABI with a fake host, then flies steep-low-us1976.ini through
# the nutate program; test_us1976_species checks the species number
# densities of plugins/atmosphere/us1976_tables.h against the standard's
# Table VIII and the accuracy of the integration and of the interpolation;
# test_us1976_knots compares the plugin's table of knots, generated at build
# time, with the integration at run time, bit for bit.
if plugin_files.has_key('us1976')
  test('us1976', executable('test_us1976', 'test_us1976.c',
      include_directories: nutate_inc,
      dependencies: [cmocka_dep, dl_dep, m_dep],
      install: false),
    args: [plugin_files['us1976']],
    env: {
      'NUTATE_PLUGIN_PATH': plugin_build_dir,
      'NUTATE_SOURCE_ROOT': meson.project_source_root(),
      'NUTATE_PROGRAM': nutate_exe.full_path(),
    },
    depends: [plugin_targets, nutate_exe],
    suite: 'atmosphere',
    timeout: 120)
  test('us1976-species', executable('test_us1976_species',
      'test_us1976_species.c',
      include_directories: [nutate_inc,
                            include_directories('../../plugins/atmosphere')],
      dependencies: [cmocka_dep, m_dep],
      c_args: us1976_fp_args,
      install: false),
    suite: 'atmosphere')
  # The plugin's knots, generated at build time (plugins/atmosphere/
  # meson.build), against the same integration at run time, bit for bit.
  test('us1976-knots', executable('test_us1976_knots',
      'test_us1976_knots.c', us1976_knots_h,
      include_directories: [nutate_inc, us1976_inc],
      dependencies: [cmocka_dep, m_dep],
      c_args: us1976_fp_args,
      install: false),
    suite: 'atmosphere')
endif

# The us1976 wind (steady and profile), through the core's config reading
# and the plugin's ABI (tests/atmosphere/test_wind.c).
if plugin_files.has_key('us1976')
  test('us1976-wind', executable('test_wind', 'test_wind.c',
      dependencies: [nutate_core_dep, cmocka_dep],
      install: false),
    env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
    depends: plugin_targets,
    suite: 'atmosphere')
endif
# The perturbed atmosphere through the ABI, built on the test's own base by
# a fake host: seed 0 is the base, the profiles' statistics, bad sections.
test('perturbed', executable('test_perturbed', 'test_perturbed.c',
    include_directories: nutate_inc,
    dependencies: [cmocka_dep, dl_dep, m_dep],
    install: false),
  args: [plugin_files['perturbed']],
  suite: 'atmosphere', timeout: 120)
# Composition through the real host: the perturbed atmosphere in flights
# and a campaign (tests/atmosphere/composition.sh).
test('composition', find_program('sh'),
  args: [files('composition.sh'), nutate_exe, meson.project_source_root()],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: [plugin_targets, nutate_exe], suite: 'atmosphere')
