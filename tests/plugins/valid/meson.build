# Valid test plugins (see ../meson.build): <build>/tests/plugins/valid.
valid_plugin_names = [
  'legacy_1_1',     # an ABI 1.1 atmosphere: 1.1 sizes, no kind tag
  'repeat_real',    # a repeatable number key 'layer', read at 1.2
  'slow_aero',      # 0.25 s per evaluation
  'aero_1_4',       # an ABI 1.4 aero table (no flags): gets the angles
  'guarded_atmo',   # the thesis atmosphere with an event that changes nothing
  'required_atmo',  # the thesis atmosphere, density0 required (no default)
  'needs_inertia',  # unmodified 13 states, no NO_INERTIA flag, no enter_body
  'loaded_atmo',    # the thesis atmosphere: numbers as text when loaded, destroyed, unloaded
]
foreach name : valid_plugin_names
  test_plugin_targets += shared_module(name, name + '.c',
    name_prefix: '',
    gnu_symbol_visibility: 'hidden',
    include_directories: nutate_inc,
    dependencies: [m_dep],
    install: false)
endforeach
# A plugin in C++ (plugin.h is extern "C"), when a C++ compiler is there.
have_cxx_plugin = add_languages('cpp', required: false, native: false)
if have_cxx_plugin
  test_plugin_targets += shared_module('cxx_aero', 'cxx_aero.cpp',
    name_prefix: '',
    gnu_symbol_visibility: 'hidden',
    include_directories: nutate_inc,
    override_options: ['cpp_std=c++17'],
    install: false)
endif
# An ABI 1.4 aero table, without the flags of 1.5, still gets the angle
# of attack and flies.
test('aero-abi-1-4', find_program('sh'),
  args: [files('aero_1_4.sh'), nutate_exe,
         meson.project_source_root() / 'configs/thesis/steep-low.ini',
         meson.current_build_dir() / 'aero_1_4.so'],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: [test_plugin_targets, plugin_targets], suite: 'plugins')
# Events taken at one state share one record, made again after a regime
# a record reads changes.
test('coincident-events', find_program('sh'),
  args: [files('coincident_events.sh'), nutate_exe,
         meson.project_source_root() / 'configs/thesis/steep-low.ini',
         meson.current_build_dir() / 'guarded_atmo.so'],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: [test_plugin_targets, plugin_targets], suite: 'plugins')
