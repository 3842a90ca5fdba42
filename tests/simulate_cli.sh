#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# `ridecomfort simulate`: the keys of simulation.json, byte-identical reruns
# with the same seed, a different history with another seed, bad input -> exit 2
# with nothing written; the validation report's time_domain section. Usage: simulate_cli.sh RIDECOMFORT SOURCE_DIR
set -eu
rc=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
run() { "$rc" -q simulate "$src/vehicles/scooter150.yaml" --mission "$src/vehicles/missions/mean-speed.yaml" --duration 20 "$@"; }
run --road very_good -o "$tmp/a"
run --road very_good -o "$tmp/b"
run --road very_good --seed 2 -o "$tmp/c"
for f in simulation.json time_history.csv psd.csv speed_histogram.csv; do cmp "$tmp/a/$f" "$tmp/b/$f"; done
if cmp -s "$tmp/a/time_history.csv" "$tmp/c/time_history.csv"; then echo "FAIL: seed 2 gave the same history"; exit 1; fi
python3 - "$tmp/a/simulation.json" <<'PY'
import json, math, sys
d = json.load(open(sys.argv[1]))
for k in ["seed", "duration_s", "road", "frequency_hz", "welch_psd", "frequency_domain_psd", "I_time",
          "I_frequency", "vdv_time", "speed_histogram", "speed_density"]:
    assert k in d, k
assert d["seed"] == 1 and d["duration_s"] == 20 and d["road"]["class"] == "very_good" and d["road"]["S0"] == 4e-6
n = len(d["frequency_hz"])
for k in ["welch_psd", "frequency_domain_psd"]:
    for a in ["saddle_x", "saddle_z"]:
        assert len(d[k][a]) == n and all(math.isfinite(x) and x >= 0 for x in d[k][a]), (k, a)
# the histogram is a density of the analysed time: it integrates to at most 1 over its
# edges, less only by the samples the speed controller's lag puts outside [vmin, vmax]
e, h = d["speed_histogram"]["edges_mps"], d["speed_histogram"]["density"]
mass = sum(h[i] * (e[i + 1] - e[i]) for i in range(len(h)))
assert 0.99 < mass < 1 + 1e-9, mass  # 1.0 measured for this 20 s run (0.946 before the controller's fix)
# 20 s of the mean-speed mission on the very good road (a sweep at up to 2 m/s^2 and about
# 1 % lift-off): I within 30 %, 1.22 measured; the 5 % check is test_simulate (240 s, linear vehicle)
assert abs(d["I_time"] / d["I_frequency"] - 1) < 0.30, (d["I_time"], d["I_frequency"])
PY
# two roads in one run (the paper's Fig. 11): both in simulation.json (roads[], the first also at the
# top level), per-road CSVs and excerpts, one Fig. 11 with four curves per axis
run --road very_good,average -o "$tmp/two"
python3 - "$tmp/two/simulation.json" "$tmp/two/figures/fig11-simulated-psd.csv" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert [r["road"]["class"] for r in d["roads"]] == ["very_good", "average"], d["roads"]
assert d["road"] == d["roads"][0]["road"] and d["I_time"] == d["roads"][0]["I_time"]
assert d["roads"][1]["road"]["S0"] == 64e-6
# the average road is 16 times the very good one in S0: I about 4 times (3.95 measured for 60 s, 20 s here)
q = d["roads"][1]["I_time"] / d["roads"][0]["I_time"]
assert 3 < q < 5, q
series = {tuple(l.split(",")[:2]) for l in open(sys.argv[2]).read().splitlines()[1:]}
want = {(p, f"{r} road {k}") for p in "01" for r in ("very good", "average") for k in ("linear", "non-linear")}
assert series == want, series
PY
for f in psd-average.csv time_history-average.csv speed_histogram-average.csv figures/time-history-average.pdf; do
    [ -s "$tmp/two/$f" ] || { echo "FAIL: two roads: $f missing"; exit 1; }
done
set +e
run --road very_good,nowhere -o "$tmp/e" 2>/dev/null
s=$?
set -e
[ "$s" = 2 ] && [ ! -e "$tmp/e" ] || { echo "FAIL: --road very_good,nowhere: exit $s or output written"; exit 1; }
# the work estimate, checked before any work (src/cli/simulate.c): 3 roads x
# (1200 s + the 3 s lead-in) = 3609 simulated seconds, above the 3600 limit
set +e
"$rc" -q simulate "$src/vehicles/scooter150.yaml" --mission "$src/vehicles/missions/mean-speed.yaml" \
    --duration 1200 --road very_good,good,average -o "$tmp/w" 2>"$tmp/w.err"
s=$?
set -e
[ "$s" = 2 ] && [ ! -e "$tmp/w" ] || { echo "FAIL: 3609 simulated seconds: exit $s or output written"; exit 1; }
grep -q "expected at most 3600 simulated seconds (3 roads x (duration + 3 s lead-in)), found 3609: .* or --allow-large" \
    "$tmp/w.err" || { echo "FAIL: work estimate message: $(cat "$tmp/w.err")"; exit 1; }
# a timed speed log is replayed (10 s of it here), and says so
"$rc" -q simulate "$src/vehicles/scooter150.yaml" --mission "$src/tests/data/missions/replay.yaml" --duration 10 -o "$tmp/r"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['speed_source'] == 'log replay' and d['duration_s'] == 10, d['speed_source']" "$tmp/r/simulation.json"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['speed_source'] == 'density sweep'" "$tmp/a/simulation.json"
set +e
"$rc" -q simulate "$src/vehicles/scooter150.yaml" --mission "$src/vehicles/missions/mean-speed.yaml" --road nowhere -o "$tmp/d" 2>/dev/null
s=$?
set -e
[ "$s" = 2 ] || { echo "FAIL: bad road exit $s"; exit 1; }
[ ! -e "$tmp/d" ] || { echo "FAIL: output written for bad input"; exit 1; }
# the validation template: the time_domain section (Fig. 11 on both roads) and the validity flag
"$rc" -q report "$src/vehicles/scooter150.yaml" --template "$src/templates/validation.yaml" --date 2026-12-14 -o "$tmp/val"
pdftotext -layout "$tmp/val/report.pdf" "$tmp/val.txt"
for want in "Time-domain simulation of the non-linear model" "the paper's Fig. 11" "front tyre" "linear result is doubtful"; do
    grep -q "$want" "$tmp/val.txt" || { echo "FAIL: validation report lacks '$want'"; exit 1; }
done
for f in sim11-linear-vs-nonlinear-psd sim-history-average sim-speed-histogram; do
    [ -s "$tmp/val/figures/$f.pdf" ] && [ -s "$tmp/val/figures/$f.csv" ] || { echo "FAIL: $f missing"; exit 1; }
done
python3 -c "import json,sys; m=json.load(open(sys.argv[1]))['missions'][0]; assert 'validity' in m and m['validity']['reasons'], m.get('validity')" "$tmp/val/results.json"
echo "simulate CLI: ok"
