ridecomfort-report(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-report - design-review report: report.pdf, figures/, results.json

# SYNOPSIS

*ridecomfort report* VEHICLE.yaml | --frf TEST.yaml  [--mission M.yaml ...] [--template T.yaml] -o DIR [OPTIONS]

# DESCRIPTION

Design-review report laid out from a template: DIR/report.pdf, every figure in DIR/figures/ as PDF, SVG, PNG and CSV, DIR/results.json and, for a template with an animations section, DIR/modes/<mode>.gif. Progress is shown on a terminal.

# OPTIONS

*--mission* _M.yaml_
	mission file (repeatable) (default: the template's)

*--frf* _TEST.yaml_
	report of a rig test's measured FRFs instead of a vehicle model (no vehicle, modes, sensitivity or animation sections)

*--template* _T.yaml_
	report template (default: DATADIR/templates/design-review.yaml (see FILES in *ridecomfort*(1)))

*-o, --output* _DIR_
	output directory (created)

*--date* _YYYY-MM-DD_
	report date (default: the template's, SOURCE\_DATE\_EPOCH, or the vehicle file's modification date)

*--dpi* _N_
	PNG resolution of the figures, pixels per inch (default: 150)

*--no-animations*
	leave out the animation sections (no OSMesa rendering)

*--frames* _N_
	frames per mode animation loop (default: 48)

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
