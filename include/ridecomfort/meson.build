# The public headers (installed) and the generated version header.
ver = meson.project_version().split('.')
version_conf = configuration_data()
version_conf.set('VERSION', meson.project_version())
version_conf.set('MAJOR', ver[0])
version_conf.set('MINOR', ver[1])
version_conf.set('PATCH', ver[2])
version_h = configure_file(input : 'version.h.in', output : 'version.h', configuration : version_conf)

public_headers = files(
  'api.h',
  'status.h',
  'vec.h',
  'vehicle.h',
  'diag.h',
  'mission.h',
  'template.h',
  'study.h',
  'config.h',
  'model.h',
  'trim.h',
  'linearize.h',
  'modes.h',
  'frf.h',
  'forced.h',
  'road.h',
  'weighting.h',
  'comfort.h',
  'analysis.h',
  'report.h',
  'anim.h',
  'ridecomfort.h',
)
install_headers(public_headers, version_h, subdir : 'ridecomfort')
