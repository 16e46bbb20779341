# Fuzz targets (docs/reliability.md, "Fuzzing").  Each target is linked
# with the plain replay driver fuzz-main.c, and the suite 'fuzz-regress'
# replays every committed input in tests/fuzz/<target>/: the seeds, the
# corpus the campaigns kept, and the inputs of every bug found.  With
# -Dfuzz=true (clang; tests/fuzz/run-campaign.sh) they are linked with
# libFuzzer instead, which the suite runs with -runs=0: a replay of the
# same inputs.
fuzz_targets = ['fuzz-config', 'fuzz-params', 'fuzz-table', 'fuzz-baseline', 'fuzz-mc-row']
libfuzzer = get_option('fuzz')
foreach name : fuzz_targets
  exe = executable(name, name + '.c', libfuzzer ? [] : 'fuzz-main.c',
    dependencies: nutate_core_dep,
    include_directories: include_directories('../../plugins/aero'),
    link_args: libfuzzer ? ['-fsanitize=fuzzer'] : [],
    install: false)
  test(name, exe,
    args: [meson.current_source_dir() / name] + (libfuzzer ? ['-runs=0'] : []),
    env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
    depends: plugin_targets,
    suite: 'fuzz-regress',
    timeout: 300)
endforeach
