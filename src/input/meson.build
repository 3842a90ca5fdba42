# Input: YAML files (node tree, one schema per file kind), the CSV speed log
# and diagnostics. The only code with yaml.h.
input_lib = static_library('rcinput', files(
    'diag.c',
    'yaml_tree.c',
    'schema.c',
    'vehicle_schema.c',
    'overrides.c',
    'speed_log.c',
    'mission_schema.c',
    'template_schema.c',
    'uff58.c',
    'frf_csv.c',
    'rig_schema.c',
    'thresholds_schema.c',
    'flatten.c',
  ),
  include_directories : [pub_inc],
  dependencies : [m_dep, yaml_dep])
