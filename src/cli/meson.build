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
  ),
  include_directories : [pub_inc, version_inc, output_inc],
  link_with : [output_lib],
  dependencies : [ridecomfort_dep],
  install : true)
