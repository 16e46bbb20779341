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
  'thesis-cone': 'aero/thesis_cone.c',
  'constant': 'aero/constant.c',
  'table': 'aero/table.c',
  'fixed': 'policy/fixed.c',
  'band-policies': 'policy/band_policies.c', # altitude-bands, adaptive
}
plugin_targets = []
plugin_files = {}
foreach name, src : plugin_sources
  t = shared_module(name, src,
    name_prefix: '',
    gnu_symbol_visibility: 'hidden',
    include_directories: nutate_inc,
    dependencies: [m_dep],
    install: true,
    install_dir: plugin_install_dir)
  plugin_targets += t
  plugin_files += {name: t}
endforeach
plugin_build_dir = meson.current_build_dir()
alias_target('plugins', plugin_targets)
