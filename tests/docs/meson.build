# Documentation that is generated from, or copied from, the code, checked
# so that it cannot drift (suite 'docs'):
#  - docs/config-reference.md is exactly `nutate describe --markdown`;
#  - the README's table of plugins lists every plugin the build ships;
#    regenerate it with `ninja -C build update-config-reference`;
#  - every marked code block of docs/plugin-guide.md is a verbatim excerpt
#    of the docs/examples/ file it names;
#  - docs/embedding.md shows the whole of docs/examples/embed (embed.c and
#    its meson.build), in order, and its excerpts of nutate.h and the
#    library are verbatim.
docs_sh = find_program('sh')
config_reference = meson.project_source_root() / 'docs' / 'config-reference.md'
check_reference = files('check-reference.sh')
test('config-reference', docs_sh,
  args: [check_reference, nutate_exe, config_reference],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: plugin_targets, suite: 'docs')
run_target('update-config-reference',
  command: [docs_sh, check_reference, nutate_exe, config_reference,
            '--update'],
  depends: plugin_targets)
test('readme-plugin-table', docs_sh,
  args: [files('check-plugin-table.sh'), nutate_exe,
         meson.project_source_root() / 'README.md'],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: plugin_targets, suite: 'docs')
test('plugin-guide-code', find_program('python3'),
  args: [files('check-guide.py'),
         meson.project_source_root() / 'docs' / 'plugin-guide.md',
         meson.project_source_root() / 'docs' / 'examples',
         '--root', meson.project_source_root()],
  suite: 'docs')
test('mass-code', find_program('python3'),
  args: [files('check-guide.py'),
         meson.project_source_root() / 'docs' / 'mass.md',
         meson.project_source_root() / 'docs' / 'examples',
         '--root', meson.project_source_root()],
  suite: 'docs')
test('embedding-code', find_program('python3'),
  args: [files('check-guide.py'),
         meson.project_source_root() / 'docs' / 'embedding.md',
         meson.project_source_root() / 'docs' / 'examples',
         '--root', meson.project_source_root(),
         '--whole', 'embed/embed.c', '--whole', 'embed/meson.build'],
  suite: 'docs')
# docs/nutate.1 is exactly `nutate help --man` (the table of commands and
# options); regenerate it with `ninja -C build update-man-page`.
man_page = meson.project_source_root() / 'docs' / 'nutate.1'
check_generated = files('check-generated.sh')
test('man-page', docs_sh,
  args: [check_generated, nutate_exe, man_page, '--', 'help', '--man'],
  suite: 'docs')
run_target('update-man-page',
  command: [docs_sh, check_generated, nutate_exe, man_page, '--update',
            '--', 'help', '--man'])
# The example outputs the README and the guides show (blocks marked
# <!-- output of: COMMAND -->) are what the program prints, times and
# rates masked.
test('example-outputs', find_program('python3'),
  args: [files('check-outputs.py'), '--program', nutate_exe,
         '--root', meson.project_source_root(),
         meson.project_source_root() / 'README.md',
         meson.project_source_root() / 'docs' / 'aero.md',
         meson.project_source_root() / 'docs' / 'mass.md',
         meson.project_source_root() / 'docs' / 'monte-carlo.md',
         meson.project_source_root() / 'docs' / 'policies.md',
         meson.project_source_root() / 'docs' / 'regression.md',
         meson.project_source_root() / 'docs' / 'viewer.md'],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: plugin_targets, suite: 'docs', timeout: 300)
