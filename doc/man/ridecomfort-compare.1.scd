ridecomfort-compare(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-compare - variants against a base: comparison.pdf, .json, .csv, summary.md, junit.xml

# SYNOPSIS

*ridecomfort compare* BASE.yaml [VARIANT.yaml...] [--frf TEST.yaml ...] [--mission M.yaml ...] [--thresholds T.yaml] -o DIR

# DESCRIPTION

Variants against a base design: DIR/comparison.pdf (keys that differ, modes, indices and their changes, overlays), comparison.json, comparison.csv, summary.md and junit.xml.

# OPTIONS

*--mission* _M.yaml_
	mission file (repeatable) (default: the four missions of DATADIR/templates/design-review.yaml (see FILES in *ridecomfort*(1)))

*--thresholds* _T.yaml_
	limits on results (schema in vehicles/README.md); exit status 4 when one fails

*-o, --output* _DIR_
	output directory (created)

*--frf* _TEST.yaml_
	a rig test's measured FRFs as a further variant (model against measurement) (repeatable)

*--speed* _V_
	speed of the modal table, m/s (default: 20)

*--date* _YYYY-MM-DD_
	date of the sheet (default: SOURCE\_DATE\_EPOCH, or the base file's modification date)

*--dpi*
	PNG resolution of the figures (default: 150)

*--allow-large*
	run even when the work estimate of every design's analysis is beyond the limit (see README)

*-q, --quiet*
	no notes or progress on stderr (errors only)

*-v, --verbose*
	also say what is computed and written

*-h, --help*
	show this help Exit status: 0 every threshold holds (or none given), 4 a threshold fails (all files are written), 2 invalid input (nothing written), 3 numerical failure, 1 other errors.

# EXIT STATUS

0 success, 2 invalid input (a file:line:col diagnostic on stderr, nothing written), 3 numerical failure (no trim, unstable vehicle, singular system), 4 a threshold of *compare* failed, 1 other errors.

# SEE ALSO

*ridecomfort*(1)
