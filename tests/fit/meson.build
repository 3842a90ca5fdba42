# SPDX-License-Identifier: GPL-3.0-or-later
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

# The fit reproduced (issue 10): vehicles/scooter150.yaml is the last stage of
# the documented fit (README.md, "Reproduction of the paper"), rounded to 4
# significant digits. This reruns that stage, `fit_scooter fit
# scooter150-stage1.yaml . 2000 0` (2000 Nelder-Mead evaluations, about 15 s
# of CPU), and checks every fitted value against the shipped file within 5e-4
# of the value plus 1e-3 of its range (fit_scooter.c, compare_shipped).
test('fit-reproduce', fit_scooter,
  args : ['reproduce', meson.current_source_dir() / 'scooter150-stage1.yaml', meson.project_source_root(),
          '2000', '0', meson.project_source_root() / 'vehicles' / 'scooter150.yaml'],
  # The 2000-evaluation Nelder-Mead path depends on the last bits of LAPACK's
  # results, which differ between OpenBLAS kernels: with the Haswell/Zen kernels
  # (OPENBLAS_CORETYPE=Haswell) fork_offset refits to 0.0260, not the shipped
  # 0.0308. The shipped fit was run with the SkylakeX kernels, and the Nehalem
  # kernels (SSE4.2, every x86-64 CPU since 2008) follow the same path, so the
  # reproduction is checked with those on any machine.
  env : {'OPENBLAS_CORETYPE' : 'Nehalem'},
  suite : ['unit', 'slow'], timeout : 300)
