ridecomfort-linearize(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-linearize - trim and linear matrices as JSON on stdout

# SYNOPSIS

*ridecomfort linearize* VEHICLE.yaml [--speed V]

# DESCRIPTION

Trim at speed V and the linear matrices M, C, K, C\_road, K\_road and output rows D, as JSON on stdout.

# OPTIONS

*--speed* _V_
	trim and linearisation speed, m/s (default: 20)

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
