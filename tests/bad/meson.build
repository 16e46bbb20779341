# The catalogue of bad configurations: one case per file, most of them a
# copy of configs/thesis/steep-low.ini with one thing broken and a header
# saying what nutate must do (see tests/tools/run_catalogue.c).  Add a
# case: write NAME.ini and list NAME here ('catalogue-complete' fails on
# an unlisted file).
catalogue_cases = [
  'missing-config',
  'check-study-bad-key',
  'check-manifest-bad-run',
  'check-study-bad-overlay',
  'dispersion-correlations-inconsistent',
  'dispersion-unknown-key',
  'dispersion-seed-2p64',
  'dispersion-seed-negative',
  'dispersion-correlation-twice',
  'unreadable-config',
  'syntax-error',
  'unknown-section',
  'unknown-key',
  'missing-required-key',
  'duplicate-key',
  'not-a-number',
  'nan',
  'inf',
  'vector-count',
  'wrong-dimension',
  'bare-number',
  'unknown-unit',
  'negative-mass',
  'zero-length',
  'zero-step',
  'inertia-not-positive-definite',
  'flight-path-angle-out-of-range',
  'latitude-out-of-range',
  'integrator-not-a-choice',
  'policy-unknown-formulation',
  'no-formulation',
  'missing-plugin-key',
  'unknown-plugin',
  'wrong-kind',
  'create-fails',
  'broken-plugin-file',
  'override-unknown-key',
  'override-unknown-section',
  'override-malformed',
  'override-bad-value',
  'unexpected-argument',
  'output-not-writable',
  'nan-aero',
  'fatal-atmo',
  'unstable',
  'no-impact',
  # the config file and its text (ini_file.c, files.c)
  'config-nul-byte',
  'config-carriage-return',
  'config-byte-order-mark',
  'config-long-section-name',
  'config-fifo',
  'config-dev-zero',
  'config-too-large',
  # plugins and the ABI (loader.c, config.c, model.c)
  'plugin-ops-wrong-kind',
  'plugin-ops-untagged',
  'plugin-null-guard',
  'plugin-silent-create',
  'plugin-fifo',
  'repeatable-not-a-number',
  'repeatable-out-of-range',
  # bounded runs and what is refused before the flight (simulation.c,
  # settings.c, bands.h)
  'step-count-bound',
  'step-below-resolution',
  'max-steps-reached',
  'output-interval-resolution',
  'event-tolerance-unreachable',
  'stop-above-start',
  'mach-band-no-speed-of-sound',
  'band-option-twice',
  'band-inf',
  'guard-name-too-long',
  'retry-forever',
  'retry-forever-controlled',
  'mach-overflow',
  # the table plugin's file (plugins/aero/table_csv.h)
  'table-fifo',
  'table-dev-zero',
]
catalogue_files = []
foreach name : catalogue_cases
  catalogue_files += files(name + '.ini')
endforeach
catalogue_env = {'NUTATE_TEST_PLUGINS': test_plugin_dir}
foreach name : catalogue_cases
  test(name, run_catalogue,
    args: [nutate_exe, files(name + '.ini')],
    env: catalogue_env,
    depends: [test_plugin_targets, plugin_targets],
    suite: 'catalogue',
    timeout: 90)
endforeach
test('catalogue-complete', run_catalogue,
  args: ['--check-listed', meson.current_source_dir()] + catalogue_files,
  suite: 'catalogue')
