# The viewer (docs/viewer.md), suite 'view': the page `nutate run --view`
# and `nutate view` write, and, with Chromium (-Dbrowser, on in CI), the
# page drawn in a headless browser and checked against the trajectory.
view_python = find_program('/usr/bin/python3', 'python3')
view_check = files('check_view.py')
view_config = meson.project_source_root() / 'configs/thesis/steep-low.ini'
test('view-page', view_python,
  args: [view_check, 'page', nutate_exe, view_config,
         meson.current_build_dir() / 'page', test_plugin_dir / 'nan_aero.so'],
  env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
  depends: [plugin_targets, test_plugin_targets], suite: 'view',
  timeout: 120)
chromium = find_program('chromium', required: get_option('browser'))
if chromium.found()
  test('view-browser', view_python,
    args: [view_check, 'browser', nutate_exe, view_config,
           meson.current_build_dir() / 'browser', chromium.full_path()],
    env: {'NUTATE_PLUGIN_PATH': plugin_build_dir},
    depends: plugin_targets, suite: 'view', timeout: 600)
endif
