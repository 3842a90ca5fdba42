# SPDX-License-Identifier: GPL-3.0-or-later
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
  # Only declarations marked RC_API (include/ridecomfort/api.h) are exported.
  '-fvisibility=hidden',
  # No fused multiply-adds but the ones the code asks for (fma(), intrinsics):
  # GCC's default in ISO C mode, and Clang's with it, so that the FRF grid's
  # run-time paths give the same bits (test frf-paths).
  '-ffp-contract=off',
]), language : 'c')

# allocation-failure build (tests/alloc): every call keeps its caller's frame,
# so that tests/alloc/alloc_fail.c can tell which allocations a loader makes
if get_option('alloc_fail')
  add_project_arguments('-fno-optimize-sibling-calls', language : 'c')
endif

# libFuzzer: every object of ours carries the coverage instrumentation; the
# harnesses (tests/fuzz) link the fuzzer's main.
if get_option('fuzz')
  if cc.get_id() != 'clang'
    error('-Dfuzz=true needs clang: CC=clang meson setup build-fuzz -Dfuzz=true -Db_sanitize=address,undefined')
  endif
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'c')
  add_project_link_arguments('-fsanitize=fuzzer-no-link', language : 'c')
endif

m_dep = cc.find_library('m')
yaml_dep = dependency('yaml-0.1')
lapacke_dep = dependency('lapacke')
openblas_dep = dependency('openblas')
gsl_dep = dependency('gsl')
fftw_dep = dependency('fftw3')
cairo_dep = dependency('cairo')
png_dep = dependency('libpng')
osmesa_dep = dependency('osmesa')
gif_dep = cc.find_library('gif', has_headers : ['gif_lib.h'])
thread_dep = dependency('threads')
dl_dep = dependency('dl')
webp_dep = dependency('libwebpmux', required : false)
pangocairo_dep = dependency('pangocairo')
# FcInit on a thread of its own before the first figure (src/output/text.c)
fontconfig_dep = dependency('fontconfig')

summary({
  'libyaml' : yaml_dep.version(),
  'LAPACKE' : lapacke_dep.version(),
  'OpenBLAS' : openblas_dep.version(),
  'GSL' : gsl_dep.version(),
  'Cairo' : cairo_dep.version(),
  'Pango' : pangocairo_dep.version(),
  'Fontconfig' : fontconfig_dep.version(),
  'OSMesa' : osmesa_dep.version(),
  'giflib' : gif_dep.found(),
  'WebP (animated)' : webp_dep.found(),
}, section : 'Dependencies')

pub_inc = include_directories('include')
subdir('include/ridecomfort')

conf = configuration_data()
conf.set_quoted('RC_VERSION', meson.project_version())
configure_file(output : 'rc_version.h', configuration : conf)
version_inc = include_directories('.')

# Install layout. The library finds its data (and its renderer plugin)
# relative to its own directory, so an installed tree can be moved.
prefix = get_option('prefix')
libdir_abs = prefix / get_option('libdir')
pkgdatadir = prefix / get_option('datadir') / 'ridecomfort'
pluginreldir = 'ridecomfort'                 # LIBDIR/ridecomfort
plugindir = libdir_abs / pluginreldir
# Relative paths when the directories are inside the prefix (the default).
up_from_lib = ''
foreach p : get_option('libdir').split('/')
  up_from_lib += p != '' ? '../' : ''
endforeach
up_from_bin = ''
foreach p : get_option('bindir').split('/')
  up_from_bin += p != '' ? '../' : ''
endforeach
relocatable = not get_option('libdir').startswith('/') and not get_option('datadir').startswith('/') \
  and not get_option('bindir').startswith('/')
lib_to_data = relocatable ? up_from_lib + get_option('datadir') / 'ridecomfort' : pkgdatadir
bin_to_lib = relocatable ? '$ORIGIN/' + up_from_bin + get_option('libdir') : libdir_abs
summary({'data' : pkgdatadir, 'library to data' : lib_to_data, 'renderer plugin' : plugindir,
         'binary rpath' : bin_to_lib}, section : 'Install layout')

# One static library per stage of the data flow (src/<stage>/meson.build);
# a stage uses only the stages listed before it.
subdir('src')

install_subdir('templates', install_dir : pkgdatadir)
install_subdir('vehicles', install_dir : pkgdatadir)
install_data('doc/results.schema.json', install_dir : pkgdatadir)

subdir('doc')
subdir('examples')
subdir('tests')
