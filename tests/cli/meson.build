# The program's command-line conventions (--version, help, --help, "did
# you mean").
test('cli-conventions', find_program('sh'),
  args: [files('cli.sh'), nutate_exe, meson.project_version()],
  suite: 'cli')

# trajectory.csv's chosen columns, and the re-entry columns.
test('trajectory-columns', find_program('sh'),
  args: [files('columns.sh'), nutate_exe,
         meson.project_source_root() / 'configs/thesis/steep-low.ini'],
  suite: 'cli')
