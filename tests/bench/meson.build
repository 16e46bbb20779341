# Benchmarks: `meson test -C build --benchmark`.  They measure, they do
# not pass or fail on speed (the machines are shared and noisy).
bench_throughput = executable('bench_throughput', 'bench_throughput.c',
  dependencies: nutate_core_dep)
benchmark('throughput', bench_throughput,
  args: [meson.project_source_root() / 'configs/thesis/steep-low.ini', '200'],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: plugin_targets, timeout: 600)
if get_option('peers')
  subdir('peers')   # -Dpeers=true: GSL and SUNDIALS, never in the product
endif
