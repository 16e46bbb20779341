# The mass plugins (docs/mass.md), suite 'mass': the ablating heat shield
# (plugins/mass/ablation.c) and the heat load the core integrates with the
# state.  Each script is called as SCRIPT NUTATE SOURCE_ROOT and prints
# what it measured.
#   mass-zero-rate    a heated area of 0 is the [vehicle] body bit for bit:
#                     configs/regress/all.ini (every combination) and a
#                     trajectory.csv; an area of 1 ft^2 differs
#   mass-torque-free  no aero, an ablating axisymmetric body: inertial H
#                     and the spin H1 / Ixx(t) conserved, the coning phase
#                     against its closed form, for the four formulations
#                     (RK4) and strang and yoshida (free-rigid-body), each
#                     error at rounding or falling at the method's order
#   mass-agreement    configs/ablation steep-low and shallow-high: every
#                     formulation and integrator against dop853 at the
#                     impact, errors falling at the method's order (prints
#                     strang's and yoshida's observed orders)
#   mass-loss         mass, inertia, cm_x against the plugin's formulas on
#                     every row, the heat load against Simpson's rule of
#                     the heating rate, the minimum mass, and refusals
mass_python = find_program('/usr/bin/python3', 'python3')
mass_env = {'NUTATE_PLUGIN_PATH': plugin_build_dir}
mass_args = [nutate_exe, meson.project_source_root()]
foreach t : [['mass-zero-rate', 'zero_rate.py'],
             ['mass-torque-free', 'torque_free.py'],
             ['mass-agreement', 'agreement.py'],
             ['mass-loss', 'mass_loss.py']]
  test(t[0], mass_python, args: [files(t[1])] + mass_args, env: mass_env,
    depends: plugin_targets, suite: 'mass', timeout: 120)
endforeach
