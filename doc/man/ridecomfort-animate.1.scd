ridecomfort-animate(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-animate - mode-shape and forced-response animations

# SYNOPSIS

*ridecomfort animate* VEHICLE.yaml -o DIR [OPTIONS]

# DESCRIPTION

Mode-shape and forced-response animations: DIR/modes/<mode>.gif (or .webp) and <mode>-keyframes.png for every oscillating mode (or the one named by --mode), and DIR/forced/bump.gif or sine.gif. Progress is shown on a terminal.

# OPTIONS

*-o, --output* _DIR_
	output directory (created)

*--mode* _NAME_
	the one mode to animate (e.g. pitch, "front hop") (default: every oscillating mode)

*--frames* _N_
	frames per loop (default: 48)

*--size* _WxH_
	frame size, pixels (default: 640x360)

*--format* _gif|webp_
	animation file format (default: gif)

*--real-time*
	play each loop at the motion's own period (fewer frames, at least 20 ms each) instead of 2 s per loop; every frame states the time scale either way

*--speed* _V_
	trim speed, m/s (default: 20)

*--bump* _H,L_
	forced response over a cosine bump of height H and length L, m (default: 0.03,0.5)

*--sine* _A,F_
	forced response over a sine road of amplitude A and frequency F (instead of the bump), m and Hz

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
