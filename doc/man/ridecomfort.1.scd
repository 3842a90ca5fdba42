ridecomfort(1)
; SPDX-License-Identifier: GPL-3.0-or-later

# NAME

ridecomfort - ride comfort of motorcycles and scooters by the frequency-domain method

# SYNOPSIS

*ridecomfort* [*--quiet*|*--verbose*] _COMMAND_ [_OPTIONS_]

*ridecomfort* *--help* | *--version*

# DESCRIPTION

*ridecomfort* evaluates the ride comfort of a motorcycle or scooter before a prototype exists, by the frequency-domain method of Cossalter, Doria, Garbin and Lot, _A Frequency-domain Method for Evaluating the Ride Comfort of a Motorcycle_, Vehicle System Dynamics (2006). A vehicle file (YAML) describes the in-plane multibody model; mission files describe typical journeys (speed density, road, weighting). Every command checks its input first: an invalid file is reported as _file:line:col: error: message_ with exit status 2, and nothing is written.

Each command has its own page, *ridecomfort-*_COMMAND_(1), and lists its options, units and defaults with *--help*.

# COMMANDS

*modes* VEHICLE.yaml [--speed V] [--json]
	modal table at speed V (m/s, default 20) (*ridecomfort-modes*(1))

*linearize* VEHICLE.yaml [--speed V]
	trim and linear matrices as JSON on stdout (*ridecomfort-linearize*(1))

*analyze* VEHICLE.yaml | --frf TEST.yaml  --mission M.yaml ... -o DIR
	FRFs (model or measured), PSDs, mission means and comfort indices (results.json and CSV files) (*ridecomfort-analyze*(1))

*fit* VEHICLE.yaml --frf TEST.yaml --vary PATH=LO:HI ... -o DIR
	vehicle parameters fitted to a rig test: fitted.yaml (a variant), fit.json, fit-report.pdf (*ridecomfort-fit*(1))

*report* VEHICLE.yaml [--mission M.yaml ...] [--template T.yaml] -o DIR
	design-review report: report.pdf, figures/, results.json (*ridecomfort-report*(1))

*animate* VEHICLE.yaml -o DIR [--mode NAME] [--format gif|webp] ...
	mode-shape and forced-response animations (*ridecomfort-animate*(1))

*compare* BASE.yaml VARIANT.yaml... [--mission M.yaml ...] [--thresholds T.yaml] -o DIR
	variants against a base: comparison.pdf, .json, .csv, summary.md, junit.xml (*ridecomfort-compare*(1))

*simulate* VEHICLE.yaml --mission M.yaml [--duration 60] [--seed N] [--road CLASS] -o DIR
	time-domain journey of the non-linear model: simulation.json, time history, Welch PSDs (*ridecomfort-simulate*(1))

*sweep* VEHICLE.yaml --set PATH=LO:HI:N [--set ...] [--mission M.yaml ...] -o DIR
	full factorial parameter sweep: sweep.csv, sweep.json, I0 figures (--jobs N, --shard K/N) (*ridecomfort-sweep*(1))

*merge* DIR1 DIR2 ... -o DIR
	join the shards of a sweep into the files one run writes (*ridecomfort-merge*(1))

*optimize* VEHICLE.yaml --vary PATH=LO:HI ... --minimize RESULT[@MISSION] [--constraint EXPR ...] -o DIR
	Nelder-Mead search for the best design within bounds and constraints (*ridecomfort-optimize*(1))

# OPTIONS

*-h, --help*
	show the commands

*-V, --version*
	show the version

*-q, --quiet*
	no notes or progress on stderr (errors only); also after _COMMAND_

*-v, --verbose*
	also say what is computed and written; also after _COMMAND_

# ENVIRONMENT

*RIDECOMFORT\_DATA\_DIR*
	directory of the shipped data (templates/, vehicles/, vehicles/missions/) instead of the installed one

*RIDECOMFORT\_PLUGIN\_DIR*
	directory of the renderer plugin ridecomfort-render.so (3D animations) instead of the installed one

*SOURCE\_DATE\_EPOCH*
	the date printed in reports when neither *--date* nor the template gives one (reproducible builds)

# FILES

_DATADIR_/ridecomfort/templates/
	report templates: design-review.yaml (the default), summary.yaml

_DATADIR_/ridecomfort/vehicles/
	example vehicles; vehicles/missions/ the missions of the paper

_LIBDIR_/ridecomfort/ridecomfort-render.so
	the OSMesa renderer, loaded only by the commands that render 3D

Both are found relative to the installed library (so an installed tree may be moved); _DATADIR_ is usually /usr/local/share or /usr/share.

# EXIT STATUS

0 success, 2 invalid input, 3 numerical failure (no trim, unstable vehicle, singular system), 4 a threshold of *compare* failed, 1 other errors (input/output, out of memory, no OpenGL context).

# SEE ALSO

*ridecomfort-modes*(1), *ridecomfort-linearize*(1), *ridecomfort-analyze*(1), *ridecomfort-fit*(1), *ridecomfort-report*(1), *ridecomfort-animate*(1), *ridecomfort-compare*(1), *ridecomfort-simulate*(1), *ridecomfort-sweep*(1), *ridecomfort-merge*(1), *ridecomfort-optimize*(1)
