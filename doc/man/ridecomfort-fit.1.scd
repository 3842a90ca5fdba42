ridecomfort-fit(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-fit - vehicle parameters fitted to a rig test: fitted.yaml (a variant), fit.json, fit-report.pdf

# SYNOPSIS

*ridecomfort fit* VEHICLE.yaml --frf TEST.yaml --vary PATH=LO:HI [--vary ...] -o DIR [OPTIONS]

# DESCRIPTION

Fit vehicle parameters to the FRFs of a rig test: weighted least squares (GSL multifit\_nlinear) on log-magnitude and phase, weights from the coherence. Writes DIR/fitted.yaml (extends VEHICLE.yaml, the fitted keys with their 95 % intervals), DIR/fit.json and DIR/fit-report.pdf; nothing when the fit fails or is not identifiable.

# OPTIONS

*--frf* _TEST.yaml_
	the rig test (schema in vehicles/README.md)

*--vary* _PATH=LO:HI_
	a parameter to fit (vehicle key path, SI) within its bounds; repeatable

*-o, --output* _DIR_
	output directory (created)

*--speed* _V_
	model speed when the rig did not roll the wheels (the test's speed otherwise), m/s (default: 1)

*--band* _LO:HI_
	frequencies fitted, Hz (default: the measured band)

*--max-iter* _N_
	Levenberg-Marquardt iterations (default: 100)

*--date* _YYYY-MM-DD_
	date printed on the report (default: SOURCE\_DATE\_EPOCH or the test file's date)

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
