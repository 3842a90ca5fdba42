# SPDX-License-Identifier: GPL-3.0-or-later
# Output: JSON and CSV results, atomic files, the plotting module, figures and
# the report (the only Cairo/Pango code), and apart from them the OSMesa
# renderer and the animation encoders (the only GL code).
output_inc = include_directories('.')
output_lib = static_library('rcoutput', files(
    'json.c',
    'output.c',
    'numfmt.c',
    'results_io.c',
    'sweep_io.c',
    'text.c',
    'plot.c',
    'png_out.c',
    'plot_ticks.c',
    'plot_contours.c',
    'plot_legends.c',
    'plot_panels.c',
    'figures.c',
    'study_figures.c',
    'sim_figures.c',
    'layout.c',
    'report.c',
    'fit_report.c',
    'validity_note.c',
    'report_sim.c',
    'report_measured.c',
    'comparison.c',
    'comparison_io.c',
  ),
  include_directories : [pub_inc, version_inc],
  dependencies : [m_dep, cairo_dep, png_dep, pangocairo_dep, fontconfig_dep, lapacke_dep, thread_dep])

anim_args = webp_dep.found() ? ['-DRC_HAVE_WEBP=1'] : []
anim_lib = static_library('rcanim', files('render_loader.c', 'anim.c'),
  c_args : anim_args + [
    '-DRC_BUILD_PLUGIN_DIR="' + meson.project_build_root() / 'src' + '"',
    '-DRC_PLUGIN_REL="' + pluginreldir + '"',
  ],
  include_directories : [pub_inc, version_inc, include_directories('../input')],
  dependencies : [m_dep, gif_dep, thread_dep, dl_dep, cairo_dep, pangocairo_dep, webp_dep, lapacke_dep])

# The renderer itself (render.c, OSMesa) goes into the plugin built in
# src/meson.build; its public functions are renamed there so that only the
# forwarding functions of render_loader.c carry the public names.
render_plugin_src = files('render.c', 'render_plugin.c')
render_plugin_args = []
foreach f : ['create', 'destroy', 'draw', 'project', 'width', 'height', 'helper']
  render_plugin_args += '-Drc_renderer_' + f + '=rcp_renderer_' + f
endforeach

