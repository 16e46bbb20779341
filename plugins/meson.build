# One shared module per plugin file, exporting only nt_plugin_query.  A
# file is named as its plugin ("<name>.so"), or, when it holds several
# (band-policies.so: altitude-bands and adaptive), for what they share.
plugin_sources = {
  'quaternion': 'formulation/quaternion.c',
  'angular-momentum': 'formulation/angular_momentum.c',
  'quaternion-rate': 'formulation/quaternion_rate.c',
  'free-rigid-body': 'formulation/free_rigid_body.c',
  'exponential': 'atmosphere/exponential.c',
  'us1976': 'atmosphere/us1976.c',
  'perturbed': 'atmosphere/perturbed.c',
  'thesis-cone': 'aero/thesis_cone.c',
  'constant': 'aero/constant.c',
  'table': 'aero/table.c',
  'fixed': 'policy/fixed.c',
  'band-policies': 'policy/band_policies.c', # altitude-bands, adaptive
  'constant-mass': 'mass/constant_mass.c',
  'ablation': 'mass/ablation.c',
}
# us1976's generated table of knots (atmosphere/meson.build).
subdir('atmosphere')
plugin_extra = {
  'us1976': {'sources': [us1976_knots_h], 'inc': [us1976_inc],
             'c_args': us1976_fp_args},
}
plugin_targets = []
plugin_files = {}
foreach name, src : plugin_sources
  extra = plugin_extra.get(name, {})
  t = shared_module(name, src, extra.get('sources', []),
    name_prefix: '',
    gnu_symbol_visibility: 'hidden',
    include_directories: [nutate_inc, extra.get('inc', [])],
    c_args: extra.get('c_args', []),
    dependencies: [m_dep],
    install: true,
    install_dir: plugin_install_dir)
  plugin_targets += t
  plugin_files += {name: t}
endforeach
plugin_build_dir = meson.current_build_dir()
alias_target('plugins', plugin_targets)
