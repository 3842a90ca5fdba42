ridecomfort-modes(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-modes - modal table at speed V (m/s, default 20)

# SYNOPSIS

*ridecomfort modes* VEHICLE.yaml [--speed V] [--json]

# DESCRIPTION

The vehicle's modes at speed V: damped natural frequency, damping ratio, eigenvalue (a table, or JSON with --json). Overdamped modes are listed as such.

# OPTIONS

*--speed* _V_
	trim and linearisation speed, m/s (default: 20)

*--json*
	the modes as JSON on stdout (name, frequency, damping, eigenvalue, energy, shape)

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
