# SPDX-License-Identifier: GPL-3.0-or-later
# Comfort: road PSDs, ISO weightings, missions and their speed weights, mean
# PSDs and indices, and the analysis pipeline. Numerical core as src/model.
comfort_lib = static_library('rccomfort', files(
    'road.c',
    'weighting.c',
    'mission.c',
    'comfort.c',
    'analysis.c',
    'rig.c',
    'fit.c',
    'road_synth.c',
    'speed_history.c',
    'signal.c',
    'ride.c',
    'validity.c',
    'compare.c',
    'study.c',
    'study_grid.c',
    'optimize.c',
  ),
  c_args : cc.get_supported_arguments(['-fcx-limited-range']),
  # frf_batch.h: the engine's FRFs of a design created together (study.c)
  include_directories : [pub_inc, include_directories('../model')],
  dependencies : [m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep, thread_dep])
