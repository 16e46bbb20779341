# The peers benchmark (docs/performance.md, "Peers"; tests/bench/peers/run.sh
# runs it all).  Built only with -Dpeers=true: GSL is GPL, and the product
# never depends on it or on SUNDIALS.
#   peers       the thesis model (model.h) through GSL, CVODE and ARKODE;
#               --pair: one of them and nutate's library, flight for flight
#   monolithic  the same model as plain C loops, no plugins: RK4, and the
#               Strang splitting of configs/splitting/ (with torque_free.h)
#   nutate_api  nutate through libnutate's API, no output files
peers_gsl_dep = dependency('gsl')
peers_sundials_deps = []
foreach lib : ['sundials_cvode', 'sundials_arkode', 'sundials_nvecserial',
               'sundials_sunnonlinsolfixedpoint', 'sundials_generic']
  peers_sundials_deps += cc.find_library(lib, required: true)
endforeach
# (with libnutate for its side-by-side mode, `peers --pair`)
peers_exe = executable('peers', 'peers.c',
  dependencies: [peers_gsl_dep, peers_sundials_deps, m_dep, libnutate_dep])
monolithic_exe = executable('monolithic', 'monolithic.c',
  include_directories: [nutate_inc,
                        include_directories('../../../plugins/formulation')],
  dependencies: m_dep)
benchmark('peers-monolithic', monolithic_exe,
  args: ['steep-low', 'quaternion', '0.0625'], suite: 'peers')
benchmark('peers-monolithic-strang', monolithic_exe,
  args: ['steep-low', 'strang', 'bands'], suite: 'peers')
# nutate through its public API, as an embedding program flies it: a
# model built once, flown without output (run.sh's "library" series).
nutate_api_exe = executable('nutate_api', 'nutate_api.c',
  dependencies: libnutate_dep)
