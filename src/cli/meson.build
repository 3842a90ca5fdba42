# SPDX-License-Identifier: GPL-3.0-or-later
# The command line: the only code that prints or exits.
ridecomfort_exe_sources = files(
    'main.c',
    'common.c',
    'options.c',
    'modes.c',
    'analyze.c',
    'fit.c',
    'report.c',
    'animate.c',
    'compare.c',
    'simulate.c',
    'sweep.c',
    'merge.c',
    'optimize.c',
    'trim_hint.c',
  )
ridecomfort_exe = executable('ridecomfort', ridecomfort_exe_sources,
  include_directories : [pub_inc, version_inc, output_inc],
  link_with : [output_lib],   # internal output helpers (JSON writer, atomic files, results, comparison sheet)
  dependencies : [ridecomfort_dep],
  install_rpath : bin_to_lib,   # relocatable: the library beside the binary's prefix
  install : true)

# -Dalloc_fail=true: the same command linked from the static libraries, every
# allocation of ours through tests/alloc/alloc_fail.c (see there), for
# tests/alloc/alloc_fail.sh. A test build only.
if get_option('alloc_fail')
  allocfail_exe = executable('ridecomfort-allocfail', ridecomfort_exe_sources,
    files('../../tests/alloc/alloc_fail.c'),
    include_directories : [pub_inc, version_inc, output_inc],
    link_whole : [input_lib, model_lib, comfort_lib, output_lib, anim_lib],
    link_args : ['-Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=strdup', '-rdynamic'],
    dependencies : [m_dep, yaml_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, cairo_dep, png_dep, pangocairo_dep, fontconfig_dep,
                    osmesa_dep, gif_dep, thread_dep, webp_dep])
endif
