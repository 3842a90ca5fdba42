ridecomfort-simulate(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-simulate - time-domain journey of the non-linear model: simulation.json, time history, Welch PSDs

# SYNOPSIS

*ridecomfort simulate* VEHICLE.yaml --mission M.yaml -o DIR [OPTIONS]

# DESCRIPTION

Integrate the non-linear model in time over a synthesised road with a speed history following the mission's density; Welch PSDs, ISO 2631-1 time-domain indices and the frequency-domain mission result beside them.

# OPTIONS

*--mission* _M.yaml_
	mission file (speed density and road)

*-o, --output* _DIR_
	output directory (created)

*--duration* _T_
	journey analysed (after a 3 s lead-in at the lowest speed); a timed speed log (speed.time\_column or speed.sample\_rate) is replayed, for its own length by default, s (default: 60)

*--seed* _N_
	seed of the road's random phases (MT19937, 0 to 4294967295) (default: 1)

*--allow-large*
	allow more than 3600 simulated seconds in all (lead-ins and every road counted)

*--road* _CLASS[,CLASS]_
	road class instead of the mission's (very\_good ... very\_poor, ISO 8608 A-H); several, comma-separated (e.g. very\_good,average: the paper's Fig. 11), each ridden with the same speed history and seed; the first road's results at the top level of simulation.json, every road's in its _roads_, the other roads' files named -_class_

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
