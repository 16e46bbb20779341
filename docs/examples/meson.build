# nutate-examples: the example plugins of docs/plugin-guide.md, built
# the way any third-party plugin is: against the installed SDK, found by
# pkg-config, never against nutate's source tree.
project('nutate-examples', 'c',
  version: '1.0',
  meson_version: '>=0.56.0',
  default_options: ['c_std=c17', 'warning_level=3'])

# The SDK: -I for <nutate/plugin.h> and <nutate/rotation.h>, and where
# plugins are installed.  Plugins link nothing of nutate's.
nutate_plugin = dependency('nutate-plugin')
plugindir = nutate_plugin.get_variable(pkgconfig: 'plugindir')
m_dep = meson.get_compiler('c').find_library('m', required: false)

# One plugin: a file named as the plugin, <name>.so (no "lib" prefix),
# that exports nothing but nt_plugin_query (hidden visibility: NT_EXPORT
# marks the one symbol).
two_layer = shared_module('two-layer', 'two_layer.c',
  name_prefix: '',
  gnu_symbol_visibility: 'hidden',
  dependencies: [nutate_plugin, m_dep],
  install: true,
  install_dir: plugindir)

# The others, the same way.
plugins = [two_layer]
foreach name, source : {'constant-aero': 'constant_aero.c',
                        'q-switch': 'q_switch.c',
                        'unit-quaternion': 'unit_quaternion.c',
                        'scaled-density': 'scaled_density.c',
                        'steady-loss': 'steady_loss.c'}
  plugins += shared_module(name, source,
    name_prefix: '',
    gnu_symbol_visibility: 'hidden',
    dependencies: [nutate_plugin, m_dep],
    install: true,
    install_dir: plugindir)
endforeach

# Tests: fly the thesis' steep, low case with the examples, with the
# nutate program found on PATH (or -Dnutate=/path/to/nutate).
nutate = find_program(get_option('nutate'), required: false)
if not nutate.found()
  warning('no nutate program found: the plugins build, the tests are off')
  subdir_done()
endif
nutate_path = nutate.full_path()
sh = find_program('sh')
check = files('check-run.sh')
configs = meson.current_source_dir() / 'configs'
out = meson.current_build_dir() / 'out'
# The examples first, then the built-in plugins (thesis-cone, quaternion,
# ...) from the SDK's plugin directory.
env = {'NUTATE_PLUGIN_PATH': meson.current_build_dir() + ':' + plugindir}

test('describe', sh, args: [check, nutate_path, out / 'describe',
    'describe', 'two-layer', '--',
    'output:atmosphere plugin', 'output:scale_height_lower'],
  env: env, depends: plugins)
test('two-layer', sh, args: [check, nutate_path, out / 'two-layer',
    'run', configs / 'steep-low-two-layer.ini', '--',
    'run.status=completed', 'impact.altitude~0,1e-6',
    'event.layer.altitude~150000,1e-5', 'event.turbulence.time'],
  env: env, depends: plugins)
# With one scale height in both layers it is the thesis atmosphere: the
# flight must match the built-in exponential one.
test('two-layer-equals-exponential', sh, args: [check, nutate_path,
    out / 'two-layer-equal', 'run', configs / 'steep-low-two-layer.ini',
    '-s', 'atmosphere.scale_height_upper=18755.0355316 ft', '--',
    'run.status=completed', 'impact.time~default,1e-6',
    'impact.downrange~default,1e-2', 'impact.speed~default,1e-3'],
  env: env, depends: plugins)
# A plugin can be named by path instead of by name.
test('by-path', sh, args: [check, nutate_path, out / 'by-path',
    'run', configs / 'steep-low-two-layer.ini',
    '-s', 'atmosphere.plugin=' + two_layer.full_path(), '--',
    'run.status=completed', 'event.layer.time'],
  env: {'NUTATE_PLUGIN_PATH': plugindir}, depends: plugins)
test('all-examples', sh, args: [check, nutate_path, out / 'examples',
    'run', configs / 'steep-low-examples.ini', '--',
    'run.status=completed', 'impact.altitude~0,1e-6',
    'event.layer.time', 'event.q-switch.time',
    'run.formulation_switches=1', 'impact.formulation=fine',
    'run.rereferences>0'],
  env: env, depends: plugins)
# A value the plugin refuses in create() (a formulation name longer than
# q-switch keeps) is named where it was set, here its -s (ABI 1.11).
long_name = 'ffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffff'
test('refused-key-named', sh, args: [check, nutate_path, out / 'refused',
    'run', configs / 'steep-low-examples.ini', '-s', 'policy.below=' + long_name,
    '--', 'exit=2', 'error:-s policy.below=' + long_name + ': [policy] below = ',
    'error:plugin \'q-switch\'', 'error:could not be created',
    'error:\'below\' is missing or longer than 63 characters'],
  env: env, depends: plugins)
# The example formulation in the thesis case: the same flight, with |q|
# put back to 1 whenever it drifts.
test('unit-quaternion', sh, args: [check, nutate_path, out / 'unit-quaternion',
    'run', configs / 'steep-low-two-layer.ini',
    '-s', 'atmosphere.scale_height_upper=18755.0355316 ft',
    '-s', 'formulation.unmodified.plugin=unit-quaternion', '--',
    'run.status=completed', 'run.rereferences>100',
    'impact.time~default,1e-3', 'impact.formulation=unmodified'],
  env: env, depends: plugins)
# A plugin built on another (ABI 1.4): scaled-density on two-layer, its
# base's layer event kept; with factor 1 the two-layer flight itself.
test('scaled-density', sh, args: [check, nutate_path, out / 'scaled',
    'run', configs / 'steep-low-scaled.ini', '--',
    'run.status=completed', 'event.layer.altitude~150000,1e-5'],
  env: env, depends: plugins)
test('scaled-density-of-one', sh, args: [check, nutate_path,
    out / 'scaled-one', 'run', configs / 'steep-low-scaled.ini',
    '-s', 'atmosphere.factor=1', '-s',
    'atmosphere.base.scale_height_upper=18755.0355316 ft', '--',
    'run.status=completed', 'impact.time~default,1e-6',
    'impact.downrange~default,1e-2', 'impact.speed~default,1e-3'],
  env: env, depends: plugins)
# The example mass plugin (ABI 1.6) on the default case: shedding nothing
# it is the constant body to the last digit, shedding 0.1 slug/s (8 % by
# the ground) it flies a lighter body.
test('steady-loss-of-none', sh, args: [check, nutate_path,
    out / 'steady-none', 'run', '-s', 'mass.plugin=steady-loss',
    '-s', 'mass.rate=0 slug/s', '-s', 'mass.floor=40 slug', '--',
    'run.status=completed', 'impact.time~default,0',
    'impact.downrange~default,0', 'impact.speed~default,0'],
  env: env, depends: plugins)
test('steady-loss', sh, args: [check, nutate_path, out / 'steady',
    'run', '-s', 'mass.plugin=steady-loss', '-s', 'mass.rate=0.1 slug/s',
    '-s', 'mass.floor=40 slug', '--', 'run.status=completed',
    'impact.altitude~0,1e-6'],
  env: env, depends: plugins)
# A config error: exit status 2 and a message naming the key.
test('bad-parameter', sh, args: [check, nutate_path, out / 'bad-parameter',
    'run', configs / 'steep-low-two-layer.ini',
    '-s', 'atmosphere.boundary=-3 km', '--', 'exit=2',
    'error:[atmosphere] boundary = -3 km: must be at least 0 km'],
  env: env, depends: plugins)
