# SPDX-License-Identifier: GPL-3.0-or-later
# Model: the vehicle, its non-linear equations, trim, linearisation, the
# first-order form, modes, FRFs and the periodic forced response.
# Numerical core: no YAML, Cairo or GL headers. Complex products and quotients
# without the C99 Annex G infinity/NaN recovery: the FRF values are finite and moderate.
model_lib = static_library('rcmodel', files(
    'status.c',
    'vehicle.c',
    'model.c',
    'trim.c',
    'trim_check.c',
    'linearize.c',
    'statespace.c',
    'eigen.c',
    'modes.c',
    'frf.c',
    'forced.c',
    'simulate.c',
    'gsl_errors.c',
  ),
  c_args : cc.get_supported_arguments(['-fcx-limited-range']),
  include_directories : [pub_inc],
  dependencies : [m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep])
