project('nutate', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>=1.0.0',
  default_options: ['c_std=c17', 'warning_level=3', 'buildtype=debugoptimized',
                    'b_ndebug=if-release'])

cc = meson.get_compiler('c')
m_dep = cc.find_library('m', required: true)
dl_dep = cc.find_library('dl', required: true)
inih_dep = dependency('inih')
cmocka_dep = dependency('cmocka', required: get_option('tests'))

add_project_arguments('-D_GNU_SOURCE', language: 'c')
# No code here reads errno after a math function: without this every sqrt
# is the instruction plus a test and a branch to the libm call that would
# set errno for a negative argument (a dozen square roots a free flow).
# The numbers are the same.
add_project_arguments(cc.get_supported_arguments('-fno-math-errno'),
                      language: 'c')

abi_major = 1
assert(cc.get_define('NT_ABI_MAJOR', prefix: '#include "nutate/plugin.h"',
    include_directories: include_directories('core/include')) ==
  abi_major.to_string(), 'abi_major must equal NT_ABI_MAJOR in plugin.h')
plugin_install_dir = get_option('libdir') / 'nutate-@0@'.format(abi_major)
nutate_inc = include_directories('core/include')

subdir('core')
subdir('plugins')
subdir('core/python')   # the Python package, after the plugins it finds
if get_option('tests')
  subdir('tests')
endif

# What a user needs beside the program: the shipped configs (the thesis
# corners, the schedules, the campaigns, the studies) and the manuals,
# under share/nutate (`nutate run share/nutate/configs/thesis/steep-low.ini`
# from anywhere: a config's tables are read beside it).
install_subdir('configs', install_dir: get_option('datadir') / 'nutate')
install_subdir('docs', install_dir: get_option('datadir') / 'nutate')
install_data('README.md', install_dir: get_option('datadir') / 'nutate')

summary({'plugin directory': get_option('prefix') / plugin_install_dir,
         'tests': get_option('tests'),
         'python package': nutate_py_found})
