# The command line: the only code that prints or exits.
ridecomfort_exe = executable('ridecomfort', files(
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
  ),
  include_directories : [pub_inc, version_inc, output_inc],
  link_with : [output_lib],   # internal output helpers (JSON writer, atomic files, results, comparison sheet)
  dependencies : [ridecomfort_dep],
  install_rpath : bin_to_lib,   # relocatable: the library beside the binary's prefix
  install : true)
