# The stages, in data-flow order: input -> model -> comfort -> output -> cli.
subdir('input')
subdir('model')
subdir('comfort')
subdir('output')

ridecomfort_lib = library('ridecomfort',
  link_whole : [input_lib, model_lib, comfort_lib, output_lib, anim_lib],
  dependencies : [m_dep, yaml_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, cairo_dep, pangocairo_dep, osmesa_dep,
                  gif_dep, thread_dep, webp_dep],
  version : meson.project_version(),
  soversion : meson.project_version().split('.')[0],
  install : true)
ridecomfort_dep = declare_dependency(link_with : ridecomfort_lib,
  include_directories : pub_inc,
  dependencies : [m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, cairo_dep, pangocairo_dep])

subdir('cli')

pkg = import('pkgconfig')
pkg.generate(ridecomfort_lib,
  name : 'ridecomfort',
  description : 'Ride comfort of motorcycles by the frequency-domain method (Cossalter et al. 2006)',
  variables : ['datadir=${prefix}/' + get_option('datadir') / 'ridecomfort', 'plugindir=${libdir}/' + pluginreldir])
