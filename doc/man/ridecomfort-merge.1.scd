ridecomfort-merge(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort-merge - join the shards of a sweep into the files one run writes

# SYNOPSIS

*ridecomfort merge* DIR1 DIR2 ... -o DIR

# DESCRIPTION

Join the shards of one sweep (the DIRs of `ridecomfort sweep --shard K/N`, in any order) into the files a single run of the sweep writes, byte for byte. Refuses shards of different sweeps (inputs, parameters or options differ), missing or repeated shards and incomplete ones; nothing is written then.

# OPTIONS

*-o, --output* _DIR_
	output directory (created): sweep.csv, sweep.json, figures/ as one run writes them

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
