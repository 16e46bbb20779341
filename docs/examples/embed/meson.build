# nutate-embed: a program that embeds nutate (docs/embedding.md), built
# the way any program is: against the installed library, found by
# pkg-config alone, never against nutate's source tree.
project('nutate-embed', 'c',
  version: '1.0',
  meson_version: '>=0.56.0',
  default_options: ['c_std=c17', 'warning_level=3'])

# -I for <nutate/nutate.h>, -L and -lnutate.
nutate = dependency('nutate')

executable('embed', 'embed.c', dependencies: nutate)

# A campaign through the applications' library: nutate-apps.pc adds
# -lnutate-apps and requires nutate.
nutate_apps = dependency('nutate-apps')

executable('campaign', 'campaign.c', dependencies: nutate_apps)
