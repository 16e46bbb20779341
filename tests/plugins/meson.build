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
  'nan_aero',       # loads; NaN force below 400,000 ft
  'fatal_atmo',     # loads; NT_EFAIL below 300,000 ft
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
