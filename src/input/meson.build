# SPDX-License-Identifier: GPL-3.0-or-later
# Input: YAML files (node tree, one schema per file kind), the CSV speed log
# and diagnostics. The only code with yaml.h.
input_lib = static_library('rcinput', files(
    'diag.c',
    'yaml_tree.c',
    'schema.c',
    'vehicle_schema.c',
    'overrides.c',
    'axis_spec.c',
    'speed_log.c',
    'mission_schema.c',
    'template_schema.c',
    'uff58.c',
    'frf_csv.c',
    'rig_schema.c',
    'thresholds_schema.c',
    'flatten.c',
    'paths.c',
  ),
  c_args : [
    '-DRC_BUILD_ROOT="' + meson.project_build_root() + '"',
    '-DRC_SOURCE_DATA_DIR="' + meson.project_source_root() + '"',
    '-DRC_LIB_TO_DATA="' + lib_to_data + '"',
    '-DRC_INSTALLED_DATA_DIR="' + pkgdatadir + '"',
  ],
  include_directories : [pub_inc],
  dependencies : [m_dep, yaml_dep, thread_dep, dl_dep])
