# Deliberately broken plugins, built into <build>/tests/plugins -- never
# into <build>/plugins, which the nutate program searches by itself.
# test_loader opens each one; the catalogue (tests/bad) reaches the ones
# that load by path, through @TESTPLUGINS@.
test_plugin_names = [
  'bad_abi_major',  # abi_major 99
  'bad_abi_minor',  # abi_minor 99
  'bad_kind',       # kind 42
  'no_entry',       # no nt_plugin_query symbol
  'bad_params',     # a parameter declared twice
  'null_create',    # create == NULL
  'small_struct',   # struct_size 8
  'create_fails',   # loads; create() fails with "deliberate failure"
  'refuse_undeclared', # loads; create() refuses keys it has not, then fails
  'nan_aero',       # loads; NaN force below 400,000 ft
  'fatal_atmo',     # loads; NT_EFAIL below 300,000 ft
  'bad_air',        # loads; a number of its air wrong below 300,000 ft
  'ops_wrong_kind', # ABI 1.2 aero descriptor with an atmosphere's ops table
  'ops_untagged',   # ABI 1.2 ops table without its kind
  'null_guard',     # loads; its guard has no name
  'silent_create',  # loads; create() fails without a message
  'silent_atmo',    # loads; eval() fails without a message below 300,000 ft
  'silent_aero',    # loads; eval() fails without a message below 300,000 ft
  'silent_policy',  # loads; choose() fails without a message
  'silent_mass',    # loads; eval() fails without a message
  'bad_mass',       # loads; spin_kept 7 or a NaN inertia from t = 1 s
  'silent_derivative', # loads; derivative() fails without a message from 1 s
  'bad_choice',     # loads; a policy whose choice is wrong (its key 'wrong')
  'retry_aero',     # loads; NT_RETRY at every evaluation
  'retry_below',    # loads; NT_RETRY below 100,000 ft, which a fall must cross
  'faint_sound',    # loads; speed of sound 1e-310 m/s: Mach overflows
  'angle_promise',  # loads; promises NT_AERO_NO_ANGLES, reads alpha: NaN loads
  'huge_force',     # loads; a finite 1e306 N force: a stage state overflows
  'nan_derivative', # loads; a formulation whose derivative is NaN from 1 s
  'huge_derivative', # loads; its derivative's finite numbers overflow when added
  'false_canonical',# loads; says its 14-number state is the canonical one
  'nan_enter',      # loads; the state its entry gives holds a NaN
  'unread_rates',   # loads; says it reads omega' alone, reads q' too
  'bad_layout',     # loads; says its quaternion starts at number 12 of 13
  'lying_layout',   # loads; its layout swaps P and V
  'lying_omega',    # loads; its layout says H where omega is, omega_of_H
  'false_order',    # loads; says canonical, 13 numbers in another order
  'lying_kick',     # loads; promises a plain kick, turns q too
  'failing_map',    # loads; its to_canonical fails from the start
  'second_bad',     # a good plugin, then one without create, in one file
  'required_default', # a parameter both NT_P_REQUIRED and defaulted
  'int_unit',       # an NT_P_INT parameter with a unit
  'blank_key',      # a parameter key with a blank
  'blank_guard',    # loads; its guard's name has a blank
  'plugin_key_1_3', # an NT_P_PLUGIN key (ABI 1.4) in an ABI 1.3 plugin
  'mass_1_5',       # a mass plugin (ABI 1.6) that says ABI 1.5
  'heat_guard_1_5', # loads; an ABI 1.5 plugin with a heat-load guard (1.6)
]
test_plugin_targets = []
foreach name : test_plugin_names
  test_plugin_targets += shared_module(name, name + '.c',
    name_prefix: '',
    gnu_symbol_visibility: 'hidden',
    include_directories: nutate_inc,
    dependencies: [m_dep],
    install: false)
endforeach
test_plugin_dir = meson.current_build_dir()
# Valid test plugins, which fly a whole run (or take long to), one level
# down in <build>/tests/plugins/valid: whatever is directly in
# <build>/tests/plugins must fail (.ci/checked.sh runs each).
subdir('valid')
# A -0 is 0, not a number below 0: an atmosphere that gives it flies.
test('atmosphere-minus-zero', find_program('sh'),
  args: [files('zero_air.sh'), nutate_exe,
         meson.project_source_root() / 'configs/thesis/steep-low.ini',
         test_plugin_dir / 'bad_air.so'],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: [test_plugin_targets, plugin_targets], suite: 'plugins')
# A plugin of a file the loader refused, named by its name: the file and
# the reason, from `nutate check` and `nutate describe`.
test('broken-by-name', find_program('sh'),
  args: [files('broken_by_name.sh'), nutate_exe,
         meson.project_source_root() / 'configs/thesis/steep-low.ini',
         test_plugin_dir],
  depends: [test_plugin_targets, plugin_targets], suite: 'plugins')
# `nutate describe PATH`: the plugins of that file, as `plugin = PATH`.
test('describe-by-path', find_program('sh'),
  args: [files('describe_by_path.sh'), nutate_exe, plugin_build_dir,
         test_plugin_dir],
  depends: [test_plugin_targets, plugin_targets], suite: 'plugins')
