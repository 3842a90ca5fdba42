# SPDX-License-Identifier: GPL-3.0-or-later
# The public headers (installed) and the generated version header.
ver = meson.project_version().split('.')
version_conf = configuration_data()
version_conf.set('VERSION', meson.project_version())
version_conf.set('MAJOR', ver[0])
version_conf.set('MINOR', ver[1])
version_conf.set('PATCH', ver[2])
version_h = configure_file(input : 'version.h.in', output : 'version.h', configuration : version_conf)

# Every header of this folder is public (installed); the api test checks that
# ridecomfort.h includes each and that each function in them is RC_API.
install_subdir('.', install_dir : get_option('includedir') / 'ridecomfort',
  exclude_files : ['meson.build', 'version.h.in'])
install_headers(version_h, subdir : 'ridecomfort')
