# The manual page and the bash completion, written by the program from its
# table of commands (commands.c, manual.c): they cannot drift from the
# options it takes.  docs/nutate.1 is the committed copy (tests/docs).
custom_target('nutate.1', output: 'nutate.1',
  command: [nutate_exe, 'help', '--man'], capture: true,
  install: true, install_dir: get_option('mandir') / 'man1')
custom_target('nutate-completion', output: 'nutate',
  command: [nutate_exe, 'help', '--bash-completion'], capture: true,
  install: true,
  install_dir: get_option('datadir') / 'bash-completion' / 'completions')
