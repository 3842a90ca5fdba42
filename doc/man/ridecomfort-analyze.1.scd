ridecomfort-analyze(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-analyze - FRFs (model or measured), PSDs, mission means and comfort indices (results.json and CSV files)

# SYNOPSIS

*ridecomfort analyze* VEHICLE.yaml | --frf TEST.yaml  --mission M.yaml [--mission ...] -o DIR [OPTIONS]

# DESCRIPTION

FRFs, road and acceleration PSDs, mission means and comfort indices: DIR/results.json and one CSV per curve, written only when everything succeeded.

# OPTIONS

*--mission* _M.yaml_
	mission file (repeatable)

*--frf* _TEST.yaml_
	measured FRFs of a rig test instead of a vehicle model (schema in vehicles/README.md)

*-o, --output* _DIR_
	output directory (created)

*--speed* _V_
	linearisation speed of the reported FRF, m/s (default: 20)

*--speeds* _A,B,..._
	speeds of the correlated FRFs and PSDs, m/s (default: 5,20,35)

*--fmax* _F_
	upper end of the frequency grid, Hz (default: 20)

*--df* _D_
	grid spacing, Hz (default: 0.05)

*--nyquist* _F,V_
	marked frequency and speed of the Nyquist data, Hz and m/s (default: 13.2,20)

*--relinearize*
	also re-linearise at every quadrature speed and report the change

*--allow-large*
	run even when the work estimate is beyond the limit (see README)

*-q, --quiet*
	no notes or progress on stderr (errors only)

*-v, --verbose*
	also say what is computed and written

*-h, --help*
	show this help

# EXIT STATUS

0 success, 2 invalid input (a file:line:col diagnostic on stderr, nothing written), 3 numerical failure (no trim, unstable vehicle, singular system), 4 a threshold of *compare* failed, 1 other errors.

# SEE ALSO

*ridecomfort*(1)
