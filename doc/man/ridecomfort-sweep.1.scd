ridecomfort-sweep(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-sweep - full factorial parameter sweep: sweep.csv, sweep.json, I0 figures (--jobs N, --shard K/N)

# SYNOPSIS

*ridecomfort sweep* VEHICLE.yaml --set PATH=LO:HI:N [--set ...] [--mission M.yaml ...] -o DIR [OPTIONS]

# DESCRIPTION

Full factorial parameter sweep: DIR/sweep.csv (one row per design: parameter values, status, bounce/pitch/hop frequency and damping, per mission I, I0, Q, Q0 and adhesion indices), DIR/sweep.json (the sweep and a summary) and I0 figures in DIR/figures/. With --shard K/N: DIR/sweep.csv of that shard and DIR/shard.json, joined by merge.

# OPTIONS

*--set* _PATH=LO:HI:N|PATH=v1,v2,..._
	a swept parameter: any numeric key of the vehicle file by its path (suspension.front.damping, geometry.swingarm\_pivot[1]); repeat for a full factorial grid (repeatable)

*--mission* _M.yaml_
	mission file (repeatable) (default: the paper's four (templates/design-review.yaml))

*-o, --output* _DIR_
	output directory (created)

*-j, --jobs* _N_
	threads; the files do not depend on N (default: all cores)

*--shard* _K/N_
	compute only shard K of N (contiguous designs) for `ridecomfort merge`

*--allow-large*
	allow a grid of more than 1000000 designs, or more work than the limit (the mission weights of the frequency grid; see README)

*--speed* _V_
	speed of the modal columns, m/s (default: 20)

*--fmax* _F_
	upper end of the frequency grid, Hz (default: 20)

*--df* _D_
	grid spacing, Hz (default: 0.05)

*-q, --quiet*
	no notes or progress on stderr (errors only)

*-v, --verbose*
	also say what is computed and written

*-h, --help*
	show this help Exit status: 0 success (a design that fails is a row with its status), 2 invalid input, 3 the base design fails, 1 other errors.

# EXIT STATUS

0 success, 2 invalid input (a file:line:col diagnostic on stderr, nothing written), 3 numerical failure (no trim, unstable vehicle, singular system), 4 a threshold of *compare* failed, 1 other errors.

# SEE ALSO

*ridecomfort*(1)
