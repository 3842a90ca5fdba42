# Output: JSON and CSV results, atomic files, the plotting module, figures and
# the report (the only Cairo/Pango code), and apart from them the OSMesa
# renderer and the animation encoders (the only GL code).
output_inc = include_directories('.')
output_lib = static_library('rcoutput', files(
    'json.c',
    'output.c',
    'results_io.c',
    'sweep_io.c',
    'text.c',
    'plot.c',
    'plot_ticks.c',
    'plot_contours.c',
    'plot_legends.c',
    'plot_panels.c',
    'figures.c',
    'sim_figures.c',
    'layout.c',
    'report.c',
    'fit_report.c',
    'validity_note.c',
    'report_sim.c',
    'comparison.c',
    'comparison_io.c',
  ),
  include_directories : [pub_inc, version_inc],
  dependencies : [m_dep, cairo_dep, pangocairo_dep, lapacke_dep])

anim_args = webp_dep.found() ? ['-DRC_HAVE_WEBP=1'] : []
anim_lib = static_library('rcanim', files('render.c', 'anim.c'),
  c_args : anim_args,
  include_directories : [pub_inc, version_inc],
  dependencies : [m_dep, osmesa_dep, gif_dep, thread_dep, cairo_dep, pangocairo_dep, webp_dep, lapacke_dep])
