# The fit of the reference scooter (issue 10): `fit_scooter fit VEHICLE` runs
# it (CPU-bound: run it niced); `fit_scooter check` measures the paper's
# targets, and the test `paper-targets` checks vehicles/scooter150.yaml.
fit_scooter = executable('fit_scooter', 'fit_scooter.c', 'targets.c',
  c_args : ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"'],
  dependencies : [ridecomfort_dep, gsl_dep])

# The paper's targets on the reference scooter: Table 1 (+-3 %, +-5 points),
# Fig. 2 peaks (+-0.3 Hz) and magnitudes, Fig. 4 magnitudes, Table 3 (I0
# +-10 %, ratios +-2 %), and the Fig. 12 trends marked '1' (see README.md).
test('paper-targets', fit_scooter,
  args : ['check', meson.project_source_root() / 'vehicles' / 'scooter150.yaml', meson.project_source_root(),
          '--trends=' + paper_trends],
  suite : 'unit', timeout : 120)
