# SPDX-License-Identifier: GPL-3.0-or-later
# Built, not run as a test: `./build/tests/bench/bench` prints its figures.
executable('bench', 'bench.c',
  c_args : ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"'],
  dependencies : [ridecomfort_dep])
executable('bench_study', 'bench_study.c',
  c_args : ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"',
            '-DRC_CLI="' + ridecomfort_exe.full_path() + '"'],
  dependencies : [ridecomfort_dep])
