# The core, in layers (docs/architecture.md):
#   lib/   libnutate: the engine and its public API (nutate/nutate.h)
#   apps/  batch, dispersion and mc, study, regress: on the public API
#   cli/   the nutate program: arguments, terminal, signals, exit statuses
# A file's bytes as a C string: the built-in config, the viewer's page.
embed = executable('nutate-embed', 'tools/embed.c', native: true,
  install: false)
subdir('lib')
subdir('apps')

default_config_c = custom_target('default_config',
  input: meson.project_source_root() / 'configs/thesis/steep-low.ini',
  output: 'default_config.c',
  command: [embed, '@INPUT@', '@OUTPUT@', 'nt_default_config'])

# `nutate mc`; with -Dmpi=true its ranks split a campaign (apps/mc/mc_mpi.c).
cli_sources = files('cli/main.c', 'cli/commands.c', 'cli/manual.c',
  'cli/context.c',
  'cli/run_args.c',
  'cli/cmd_run.c', 'cli/cmd_plot.c', 'cli/cmd_view.c', 'cli/cmd_mc_replay.c', 'cli/cmd_sensitivity.c', 'cli/cmd_check.c', 'cli/cmd_plugins.c',
  'cli/cmd_describe.c', 'cli/cmd_study.c', 'cli/cmd_regress.c',
  'cli/cmd_mc.c')
cli_deps = [nutate_apps_dep]
cli_args = ['-DNT_PROGRAM_VERSION="@0@"'.format(meson.project_version())]
if get_option('mpi')
  cli_sources += files('apps/mc/mc_mpi.c')
  cli_deps += dependency('mpi', language: 'c')
  cli_args += '-DNT_HAVE_MPI=1'
endif

# Defined here, not in cli/, so that it is <build>/core/nutate: the
# program finds the build tree's plugins in <build>/plugins.
nutate_exe = executable('nutate', cli_sources, default_config_c,
  c_args: cli_args,
  include_directories: include_directories('cli'),
  dependencies: cli_deps,
  # An install into a prefix the dynamic linker does not search (a home
  # directory) still finds its libnutate.so.
  install_rpath: get_option('prefix') / get_option('libdir'),
  install: true)

# The manual page and the bash completion (cli/meson.build).
subdir('cli')

install_headers('include/nutate/plugin.h', 'include/nutate/rotation.h',
  'include/nutate/apps.h',
  'include/nutate/nutate.h', subdir: 'nutate')

pkg = import('pkgconfig')
# The plugin SDK (docs/plugin-guide.md): headers and nutate-plugin.pc, no
# library -- plugins never link against the core.  plugindir must be where
# the plugins above are installed and NT_PLUGIN_INSTALL_DIR points.
pkg.generate(
  name: 'nutate-plugin',
  filebase: 'nutate-plugin',
  description: 'Headers for building nutate plugins (plugin ABI @0@)'.format(
    abi_major),
  variables: ['plugindir=${libdir}/nutate-@0@'.format(abi_major),
              'abi_major=@0@'.format(abi_major)])
# The library (docs/embedding.md).
pkg.generate(libnutate,
  name: 'nutate',
  filebase: 'nutate',
  description: 'The nutate 6-DOF re-entry simulation engine',
  variables: ['plugindir=${libdir}/nutate-@0@'.format(abi_major),
              'abi_major=@0@'.format(abi_major)])
# The applications as a library (docs/embedding.md, section 10): its
# Requires names nutate, so that -lnutate and the -I come with it.
pkg.generate(libnutate_apps,
  name: 'nutate-apps',
  filebase: 'nutate-apps',
  description: 'The nutate applications (Monte Carlo campaigns) as a library',
  requires: 'nutate')
