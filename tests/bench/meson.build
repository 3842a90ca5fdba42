# SPDX-License-Identifier: GPL-3.0-or-later
# Built, not run as a test: `./build/tests/bench/bench` prints its figures.
executable('bench', 'bench.c',
  c_args : ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"'],
  dependencies : [ridecomfort_dep])
executable('bench_study', 'bench_study.c',
  c_args : ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"',
            '-DRC_CLI="' + ridecomfort_exe.full_path() + '"'],
  # rc_frf_create_fast_n is private to the model's static library, linked
  # after the shared one: only its FRF objects (frf, eigen, statespace) come
  # from it, so the FRF stages run from that copy, the others (and the
  # engine) from the shared library
  include_directories : [pub_inc, include_directories('../../src/model')],
  dependencies : [ridecomfort_dep, declare_dependency(link_with : model_lib), m_dep, lapacke_dep, openblas_dep,
                  gsl_dep, fftw_dep])
