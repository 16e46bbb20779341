# The applications built on libnutate: the batch worker pool, dispersion
# and Monte Carlo campaigns, studies and regressions.  common/ holds what
# they share.
apps_sources = files(
  'common/apps.c',
  'common/csv.c',
  'common/gnuplot.c',
  'common/trajectory_plot.c',
  'common/trajectory_file.c',
  'common/run_summary.c',
  'common/outcome.c',
  'common/strlist.c',
  'common/numbers.c',
  'batch/pool.c',
  'batch/batch.c',
  'mc/dispersion.c', 'mc/dispersion_read.c', 'mc/mc.c', 'mc/mc_runs.c',
  'mc/mc_track.c', 'mc/mc_replay.c', 'mc/mc_hist.c', 'mc/mc_keep.c', 'mc/mc_bootstrap.c', 'mc/mc_until.c', 'mc/mc_inputs.c', 'mc/sensitivity.c', 'mc/sensitivity_files.c',
  'mc/sensitivity_plot.c', 'mc/mc_csv.c', 'mc/mc_stats.c', 'mc/mc_summary.c',
  'mc/mc_plot.c', 'mc/mc_launcher.c', 'mc/mc_provenance.c',
  'study/study_file.c', 'study/study_sections.c', 'study/plan.c', 'study/fly.c', 'study/compare.c',
  'study/tables_csv.c', 'study/tables_md.c', 'study/plots.c',
  'study/histories.c', 'study/study.c', 'study/check.c', 'study/journal.c',
  'regress/manifest.c', 'regress/combinations.c', 'regress/baseline.c',
  'regress/report.c', 'regress/sections.c', 'regress/regress.c',
  'view/view.c', 'view/view_run.c', 'view/view_summary.c',
)
# The viewer's page and script, in the program (view/view.c).
foreach page : [['view.html', 'nt_view_html'], ['view.js', 'nt_view_js']]
  apps_sources += custom_target(page[1],
    input: 'view/page' / page[0], output: page[1] + '.c',
    command: [embed, '@INPUT@', '@OUTPUT@', page[1]])
endforeach
apps_inc = include_directories('common', 'batch', 'mc', 'study', 'regress',
  'view')
# Compiled against the public header alone: an application sees nothing
# of the library but nutate/nutate.h (and the header-only rotation.h).
nutate_apps = static_library('nutate-apps', apps_sources,
  include_directories: [apps_inc, include_directories('../include')],
  dependencies: m_dep)
# The program: the applications on the shared library.
nutate_apps_dep = declare_dependency(link_with: nutate_apps,
  include_directories: apps_inc,
  dependencies: [libnutate_dep, m_dep])

# The tests link the same applications on the static library, and may
# reach inside every layer.
nutate_core_dep = declare_dependency(link_with: nutate_apps,
  include_directories: apps_inc,
  dependencies: [nutate_lib_internal_dep, m_dep])

# libnutate-apps.so.0 (nutate/apps.h): the same applications as a shared
# library on libnutate, for bindings (the Python package's nutate.mc).
# Only the functions of nutate/apps.h are exported.
libnutate_apps = shared_library('nutate-apps', apps_sources,
  files('api/apps_api.c'),
  include_directories: [apps_inc, include_directories('../include')],
  dependencies: [libnutate_dep, m_dep],
  gnu_symbol_visibility: 'hidden',
  version: meson.project_version(),
  soversion: '0',
  install_rpath: get_option('prefix') / get_option('libdir'),
  install: true)
