project('ridecomfort', 'c',
  version : '0.1.0',
  license : 'GPL-3.0-or-later',
  meson_version : '>= 0.63',
  default_options : ['c_std=c11', 'warning_level=3', 'buildtype=debugoptimized', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments(cc.get_supported_arguments([
  '-D_DEFAULT_SOURCE',
  '-Werror=implicit-function-declaration',
  '-Werror=incompatible-pointer-types',
  '-Werror=int-conversion',
  '-Werror=return-type',
  '-Werror=format',
  '-Wno-format-truncation',
  '-Werror=shadow',
  '-Werror=vla',
  '-Werror=uninitialized',
  '-Werror=strict-prototypes',
  '-Werror=missing-prototypes',
  '-Werror=pointer-arith',
  '-Werror=sign-compare',
  '-Wno-unused-parameter',
]), language : 'c')

m_dep = cc.find_library('m')
yaml_dep = dependency('yaml-0.1')
lapacke_dep = dependency('lapacke')
openblas_dep = dependency('openblas')
gsl_dep = dependency('gsl')
fftw_dep = dependency('fftw3')
cairo_dep = dependency('cairo')
osmesa_dep = dependency('osmesa')
gif_dep = cc.find_library('gif', has_headers : ['gif_lib.h'])
thread_dep = dependency('threads')
webp_dep = dependency('libwebpmux', required : false)
pangocairo_dep = dependency('pangocairo')

summary({
  'libyaml' : yaml_dep.version(),
  'LAPACKE' : lapacke_dep.version(),
  'OpenBLAS' : openblas_dep.version(),
  'GSL' : gsl_dep.version(),
  'Cairo' : cairo_dep.version(),
  'Pango' : pangocairo_dep.version(),
  'OSMesa' : osmesa_dep.version(),
  'giflib' : gif_dep.found(),
  'WebP (animated)' : webp_dep.found(),
}, section : 'Dependencies')

inc = include_directories('include', 'src')

conf = configuration_data()
conf.set_quoted('RC_VERSION', meson.project_version())
conf.set_quoted('RC_TEMPLATE_DIR', meson.project_source_root() / 'templates')
configure_file(output : 'rc_version.h', configuration : conf)

core_src = files(
  'src/status.c',
  'src/vehicle.c',
  'src/model.c',
  'src/trim.c',
  'src/linearize.c',
  'src/statespace.c',
  'src/modes.c',
  'src/frf.c',
  'src/road.c',
  'src/weighting.c',
  'src/mission.c',
  'src/comfort.c',
  'src/analysis.c',
  'src/forced.c',
  'src/json.c',
)
config_src = files('src/diag.c', 'src/config.c', 'src/output.c', 'src/results_io.c')
# Plots and the report: the only code with Cairo and Pango.
render_src = files('src/text.c', 'src/plot.c', 'src/figures.c', 'src/report.c')
# 3D animations: the only code with GL.
anim_src = files('src/render.c', 'src/anim.c')
anim_args = webp_dep.found() ? ['-DRC_HAVE_WEBP=1'] : []
anim_lib = static_library('rcanim', anim_src,
  c_args : anim_args,
  include_directories : inc,
  dependencies : [m_dep, osmesa_dep, gif_dep, thread_dep, cairo_dep, pangocairo_dep, webp_dep, lapacke_dep])

# Numerical core: no YAML, Cairo or GL headers.
# Complex products and quotients without the C99 Annex G infinity/NaN
# recovery: the FRF values are finite and moderate.
core_lib = static_library('rccore', core_src,
  c_args : cc.get_supported_arguments(['-fcx-limited-range']),
  include_directories : inc,
  dependencies : [m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep])

ridecomfort_lib = library('ridecomfort', config_src, render_src,
  include_directories : inc,
  link_whole : [core_lib, anim_lib],
  dependencies : [m_dep, yaml_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, cairo_dep, pangocairo_dep, osmesa_dep,
                  gif_dep, thread_dep, webp_dep],
  version : meson.project_version(),
  install : true)
ridecomfort_dep = declare_dependency(link_with : ridecomfort_lib,
  include_directories : inc,
  dependencies : [m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, cairo_dep, pangocairo_dep])

install_subdir('include/ridecomfort', install_dir : get_option('includedir'))

ridecomfort_exe = executable('ridecomfort', files('src/main.c', 'src/cli_common.c', 'src/cli_modes.c', 'src/cli_analyze.c', 'src/cli_report.c', 'src/cli_animate.c'),
  include_directories : inc,
  dependencies : [ridecomfort_dep],
  install : true)

subdir('tests')
