# SPDX-License-Identifier: GPL-3.0-or-later
# The stages, in data-flow order: input -> model -> comfort -> output -> cli.
subdir('input')
subdir('model')
subdir('comfort')
subdir('output')

ridecomfort_lib = library('ridecomfort',
  link_whole : [input_lib, model_lib, comfort_lib, output_lib, anim_lib],
  dependencies : [m_dep, yaml_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, cairo_dep, png_dep, pangocairo_dep,
                  fontconfig_dep, gif_dep, thread_dep, dl_dep, webp_dep],
  version : meson.project_version(),
  soversion : meson.project_version().split('.')[0],
  install : true)
ridecomfort_dep = declare_dependency(link_with : ridecomfort_lib,
  include_directories : pub_inc,
  dependencies : [m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, cairo_dep, png_dep, pangocairo_dep])

# The OSMesa renderer as a plugin loaded on first use (src/output/render_plugin.h).
render_plugin = shared_module('ridecomfort-render', render_plugin_src,
  name_prefix : '',
  c_args : render_plugin_args,
  include_directories : [pub_inc, include_directories('output')],
  link_with : [ridecomfort_lib],
  link_args : ['-Wl,--version-script=' + (meson.current_source_dir() / 'output' / 'render_plugin.map')],
  link_depends : files('output/render_plugin.map'),
  dependencies : [m_dep, osmesa_dep],
  install : true,
  install_dir : plugindir)

subdir('cli')

pkg = import('pkgconfig')
pkg.generate(ridecomfort_lib,
  name : 'ridecomfort',
  description : 'Ride comfort of motorcycles by the frequency-domain method (Cossalter et al. 2006)',
  variables : ['datadir=${prefix}/' + get_option('datadir') / 'ridecomfort', 'plugindir=${libdir}/' + pluginreldir])
