ridecomfort-optimize(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-optimize - Nelder-Mead search for the best design within bounds and constraints

# SYNOPSIS

*ridecomfort optimize* VEHICLE.yaml --vary PATH=LO:HI [--vary ...] --minimize RESULT[@MISSION] [--constraint EXPR ...] -o DIR

# DESCRIPTION

Nelder-Mead simplex (GSL) over the varied keys within their bounds, constraints by an extreme barrier: DIR/optimum.yaml (a variant that extends the input), optimum.json, path.csv, convergence.{pdf,svg,png,csv} and DIR/compare/ (compare of the optimum against the input).

A local search from the file's design, then a scan of the box (a grid of 17, 9 x 9 or 5 x 5 x 5 designs for 1, 2, 3 parameters, 32 N Halton points beyond) and a local search from each of its best *--starts* local minima. Stopping rule of a local search: rounds of a fresh simplex at its best design, its first step *--initial-step* of each parameter's range, ending when the simplex size (in the bounded coordinates) is below *--tolerance*, followed, when a constraint is active there, by a simplex along that constraint's boundary (each design projected onto it by solving for one parameter); rounds repeat until one finds no better design (converged), or stop, not converged, at *--max-iterations* simplex iterations (of that local search) or *--max-evaluations* designs (in all). The same inputs give the same designs and the same output bytes.

# OPTIONS

*--vary* _PATH=LO:HI_
	a numeric vehicle key and its bounds (the key's SI unit) (repeatable)

*--minimize* _RESULT[@MISSION]_
	the result to minimise (a mission result without @MISSION: its mean over the missions) --constraint 'RESULT[@MISSION] <= X' a limit on any result (<= or >=; without @MISSION: on every mission) (repeatable)

*--mission* _M.yaml_
	mission file (repeatable) (default: the four missions of the default template, DATADIR/templates/design-review.yaml)

*-o, --output* _DIR_
	output directory (created)

*--max-iterations* _N_
	simplex iterations at most in each local search (over its restarts and boundary searches) (default: 400)

*--starts* _N_
	local searches from the best local minima of the scan after the one from the file's design (0: no scan), 0 to 8 (default: 3)

*--max-evaluations* _N_
	designs evaluated at most, the start besides (default: 2000)

*--tolerance* _T_
	simplex size at which a run stops, in the bounded coordinates (rad) (default: 1e-5)

*--initial-step* _F_
	first step of each simplex run, a fraction of each parameter's range, 0 < F <= 0.5 (default: 0.25)

*--speed* _V_
	speed of the modes (modes.\* results), m/s (default: 20)

*--date* _YYYY-MM-DD_
	date of the compare sheet (default: SOURCE\_DATE\_EPOCH, or the vehicle file's modification date)

*--dpi*
	PNG resolution of the figures (default: 150)

*--allow-large*
	run even when the work estimate of the most designs the search may evaluate is beyond the limit (see README)

*-q, --quiet*
	no notes or progress on stderr (errors only)

*-v, --verbose*
	also say what is computed and written

*-h, --help*
	show this help Results: I, I0, Q, Q0, weighted\_rms\_x, weighted\_rms\_z, adhesion\_index.front|rear, point\_weighted\_rms.<output>, modes.<mode>.frequency\_hz|damping\_ratio, static\_sag.front|rear. Exit status: 0 a feasible optimum, 3 no design met the constraints (nothing written), 2 invalid input (nothing written), 1 other errors.

# EXIT STATUS

0 success, 2 invalid input (a file:line:col diagnostic on stderr, nothing written), 3 numerical failure (no trim, unstable vehicle, singular system), 4 a threshold of *compare* failed, 1 other errors.

# SEE ALSO

*ridecomfort*(1)
