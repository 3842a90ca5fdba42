# SPDX-License-Identifier: GPL-3.0-or-later
# Built, not run as a test: `./build/tests/bench/bench` prints its figures.
executable('bench', 'bench.c',
  c_args : ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"'],
  dependencies : [ridecomfort_dep])
executable('bench_study', 'bench_study.c',
  c_args : ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"',
            '-DRC_CLI="' + ridecomfort_exe.full_path() + '"'],
  # rc_frf_create_fast_n is private to the model's static library: linked here
  link_with : [model_lib],
  include_directories : [pub_inc, include_directories('../../src/model')],
  dependencies : [ridecomfort_dep, m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep])
