# The core: a static library with all logic (tests link it directly) and
# the thin `nutate` program.
embed = executable('nutate-embed', 'tools/embed.c', native: true,
  install: false)
default_config_c = custom_target('default_config',
  input: meson.project_source_root() / 'configs/thesis/steep-low.ini',
  output: 'default_config.c',
  command: [embed, '@INPUT@', '@OUTPUT@', 'nt_default_config'])

core_sources = files(
  'src/batch.c',
  'src/dispersion.c',
  'src/mc.c',
  'src/study.c',
  'src/strlist.c',
  'src/regress.c',
  'src/config.c',
  'src/earth.c',
  'src/control.c',
  'src/dop853.c',
  'src/dopri5.c',
  'src/error.c',
  'src/ini_file.c',
  'src/integrator.c',
  'src/loader.c',
  'src/model.c',
  'src/output.c',
  'src/physics.c',
  'src/rk4.c',
  'src/settings.c',
  'src/simulation.c',
  'src/splitting.c',
  'src/units.c',
)
core_inc = include_directories('src', 'include')
core_args = ['-DNT_PLUGIN_INSTALL_DIR="@0@"'.format(
  get_option('prefix') / plugin_install_dir)]

nutate_core = static_library('nutate-core', core_sources,
  include_directories: core_inc,
  c_args: core_args,
  dependencies: [inih_dep, dl_dep, m_dep])
nutate_core_dep = declare_dependency(link_with: nutate_core,
  include_directories: core_inc,
  dependencies: [inih_dep, dl_dep, m_dep])

# `nutate mc`; with -Dmpi=true its ranks split a campaign (mc_mpi.c).
mc_exe_sources = ['src/cmd_mc.c']
mc_exe_deps = []
mc_exe_args = []
if get_option('mpi')
  mc_exe_sources += 'src/mc_mpi.c'
  mc_exe_deps += dependency('mpi', language: 'c')
  mc_exe_args += '-DNT_HAVE_MPI=1'
endif

nutate_exe = executable('nutate',
  mc_exe_sources,
  'src/main.c', 'src/cmd_run.c', 'src/cmd_describe.c', 'src/cmd_study.c',
  'src/cmd_regress.c',
  default_config_c,
  c_args: mc_exe_args,
  dependencies: [nutate_core_dep, mc_exe_deps],
  install: true)

install_headers('include/nutate/plugin.h', 'include/nutate/rotation.h',
  subdir: 'nutate')

# The plugin SDK (docs/plugin-guide.md): headers and nutate-plugin.pc, no
# library -- plugins never link against the core.  plugindir must be where
# the plugins above are installed and NT_PLUGIN_INSTALL_DIR points.
import('pkgconfig').generate(
  name: 'nutate-plugin',
  description: 'Headers for building nutate plugins (plugin ABI @0@)'.format(
    abi_major),
  variables: ['plugindir=${libdir}/nutate-@0@'.format(abi_major),
              'abi_major=@0@'.format(abi_major)])
