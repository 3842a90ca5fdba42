#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# sweep and merge: rows equal single `analyze` runs to the printed digits,
# files byte-identical for any --jobs and for shards merged (also by GNU
# parallel when installed), every bad input exit 2 with nothing written.
# Usage: sweep.sh RIDECOMFORT SOURCE_DIR
set -u
rc=$1
src=$2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
veh=$src/vehicles/scooter150.yaml
ms=$src/vehicles/missions
missions="--mission $ms/uniform.yaml --mission $ms/mean-speed.yaml --mission $ms/main-road.yaml --mission $ms/urban.yaml"
two="--set suspension.front.damping=500:1000:5 --set suspension.rear.damping=900,1350,1800"

run() { # description, command... (must succeed)
    what=$1; shift
    "$@" >"$tmp/out" 2>"$tmp/err" || { echo "FAIL: $what: exit status $?"; cat "$tmp/err"; fail=1; }
}
same() { # description, dir, dir
    diff -r "$2" "$3" >"$tmp/diff" 2>&1 || { echo "FAIL: $1: $2 and $3 differ"; head -n 5 "$tmp/diff"; fail=1; }
}

split_same() { # name, output dir, sweep arguments: --jobs 1 and 2, and three shards merged in any order, give the same bytes
    name=$1; out=$2; shift 2
    run "$name --jobs 1" "$rc" sweep "$veh" "$@" -o "$out" --jobs 1
    run "$name --jobs 2" "$rc" sweep "$veh" "$@" -o "$out.j2" --jobs 2
    same "$name, jobs 1 vs 2" "$out" "$out.j2"
    for k in 1 2 3; do run "$name shard $k/3" "$rc" sweep "$veh" "$@" -o "$out.sh$k" --shard $k/3 --jobs 1; done
    run "$name merge" "$rc" merge "$out.sh3" "$out.sh1" "$out.sh2" -o "$out.merged"
    same "$name, 3 shards merged vs whole" "$out" "$out.merged"
}

split_same "two parameters" "$tmp/j1" $two $missions
for f in sweep.csv sweep.json figures/sweep-I0-main-road.pdf figures/sweep-I0-urban.png figures/sweep-I0-uniform.csv; do
    [ -s "$tmp/j1/$f" ] || { echo "FAIL: $f missing"; fail=1; }
done
[ "$(wc -l < "$tmp/j1/sweep.csv")" -eq 16 ] || { echo "FAIL: expected a header and 15 rows"; fail=1; }
grep -qi nan "$tmp/j1/sweep.csv" "$tmp/j1/sweep.json" && { echo "FAIL: NaN in the sweep files"; fail=1; }

# a row equals `analyze` of the same design (written as a variant file) to every printed digit
row_is_analyze() { # sweep.csv, the variant's keys (YAML), path, value, path, value
    printf 'extends: %s\n%b\n' "$veh" "$2" > "$tmp/variant.yaml"
    rm -rf "$tmp/analyze"
    run "analyze variant" "$rc" analyze "$tmp/variant.yaml" $missions -o "$tmp/analyze"
    python3 - "$1" "$tmp/analyze" "$3" "$4" "$5" "$6" <<'PY' || fail=1
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def differ(a, b):
    # the same 10 printed digits, or a difference of one in the last one: the
    # mission weights of a sweep are a Taylor series in the wheelbase (remainder
    # < 3e-11 of w_a, mission.h) on the speed nodes of the series' wheelbase,
    # where analyze computes them on the nodes of the wheelbase itself
    x, y = float(a), float(b)
    unit = 10 ** (math.floor(math.log10(abs(y))) - 9) if y else 1e-300
    return abs(x - y) > 1.001 * unit
row = [r for r in rows if [r[k] for k in r if k.split(" ")[0] in (sys.argv[3], sys.argv[5])] == [sys.argv[4], sys.argv[6]]][0]
bad = 0
for ind in csv.DictReader(open(sys.argv[2] + "/indices.csv")):
    m = ind["mission"]
    for a, b in (("I [m/s^2]", "I [m/s^2]"), ("I0 [m/s^2/sqrt(m^3)]", "I0 [m/s^2/sqrt(m^3)]"),
                 ("Q [m/s^2 Hz^-1/4]", "Q [m/s^2 Hz^-1/4]"), ("Q0", "Q0"),
                 ("adhesion_front", "adhesion_front"), ("adhesion_rear", "adhesion_rear")):
        if differ(row[m + "_" + a], ind[b]):
            print("FAIL: %s %s: sweep %s, analyze %s" % (m, a, row[m + "_" + a], ind[b])); bad = 1
names = {"bounce": "bounce", "pitch": "pitch", "front hop": "front_hop", "rear hop": "rear_hop"}
for md in csv.DictReader(open(sys.argv[2] + "/modes.csv")):
    if md["mode"] in names:
        k = names[md["mode"]]
        for a, b in (("_frequency [Hz]", "frequency [Hz]"), ("_damping_ratio", "damping_ratio")):
            if row[k + a] != md[b]:  # modes: the same trim and linearisation, every printed digit
                print("FAIL: %s%s: sweep %s, analyze %s" % (k, a, row[k + a], md[b])); bad = 1
sys.exit(bad)
PY
}
row_is_analyze "$tmp/j1/sweep.csv" "suspension:\n  front: {damping: 625}\n  rear: {damping: 1350}" \
    suspension.front.damping 625 suspension.rear.damping 1350
# a design that needs new trims, whose wheelbase is 11-16 mm shorter than the
# base's: its mission weights from the series (2 pi f_max |dp| / v_min <= 0.4)
run "sweep stiffness" "$rc" sweep "$veh" --set suspension.front.stiffness=8000,17650 --set suspension.rear.stiffness=30000 \
    $missions -o "$tmp/stiff" --jobs 1
row_is_analyze "$tmp/stiff/sweep.csv" "suspension:\n  front: {stiffness: 8000}\n  rear: {stiffness: 30000}" \
    suspension.front.stiffness 8000 suspension.rear.stiffness 30000
# wheelbases beyond the reach of the base's series (1.30 m +- 28 mm): series
# about the wheelbases of a lattice, made by the first design that needs one;
# every file the same for any --jobs and for shards merged
split_same "wheelbases" "$tmp/wb1" --set geometry.wheelbase=1.15,1.21,1.26,1.39,1.45 --set suspension.rear.damping=900,1350 \
    $missions
for p in 1.15 1.45; do
    row_is_analyze "$tmp/wb1/sweep.csv" "geometry: {wheelbase: $p}\nsuspension:\n  rear: {damping: 1350}" \
        geometry.wheelbase $p suspension.rear.damping 1350
done

# three parameters (small multiples), a list and a geometry key (through the schema walk)
three="--set suspension.front.stiffness=14000:20000:3 --set suspension.rear.damping=1000,1500 --set geometry.swingarm_pivot[1]=0.43:0.47:3"
run "sweep 3 --jobs 1" "$rc" sweep "$veh" $three --mission "$ms/main-road.yaml" -o "$tmp/t1" --jobs 1
run "sweep 3 --jobs 2" "$rc" sweep "$veh" $three --mission "$ms/main-road.yaml" -o "$tmp/t2" --jobs 2
same "3 parameters, jobs 1 vs 2" "$tmp/t1" "$tmp/t2"
for k in 1 2; do run "3 parameters shard $k/2" "$rc" sweep "$veh" $three --mission "$ms/main-road.yaml" -o "$tmp/ts$k" --shard $k/2; done
run "merge 3 parameters" "$rc" merge "$tmp/ts1" "$tmp/ts2" -o "$tmp/tm"
same "3 parameters, shards vs whole" "$tmp/t1" "$tmp/tm"
[ -s "$tmp/t1/figures/sweep-I0-main-road.svg" ] || { echo "FAIL: small multiples missing"; fail=1; }

# a design that does not trim is a row with its named status and empty cells, never NaN
run "sweep with failures" "$rc" sweep "$veh" --set suspension.rear.stiffness=300,16000 --set suspension.front.damping=500,1000 \
    --mission "$ms/urban.yaml" -o "$tmp/f"
grep -Eq '^0,300,500,no_trim,,,,,,,,,,,,,,,"?no trim: ' "$tmp/f/sweep.csv" || { echo "FAIL: no_trim row"; head -n 2 "$tmp/f/sweep.csv"; fail=1; }
grep -q '"status": {"no_trim": 2, "ok": 2}' "$tmp/f/sweep.json" || { echo "FAIL: status counts"; fail=1; }
grep -qi nan "$tmp/f/sweep.csv" "$tmp/f/sweep.json" "$tmp/f/figures/sweep-I0-urban.csv" && { echo "FAIL: NaN written"; fail=1; }

# parameter columns carry the key's unit from the vehicle schema (its descriptions in
# src/input/vehicle_schema.c: "damping coefficient in N s/m", a point "z in m", "lift area Cl*A in
# m^2, positive upwards", "longitudinal slip stiffness in N per unit slip", "rolling resistance
# coefficient" without a unit, "Coulomb friction force in N" for a key the file leaves out)
U="--set suspension.front.damping=500,900 --set geometry.swingarm_pivot[1]=0.36,0.37 --set aerodynamics.lift_area=0.04,0.05"
U="$U --set tyres.rear.slip_stiffness=15000,18000 --set tyres.rear.rolling_resistance=0.01,0.02 --set suspension.front.friction=0,5"
run "units sweep" "$rc" sweep "$veh" $U --mission "$ms/urban.yaml" -o "$tmp/units" --jobs 2
want='design,suspension.front.damping [N s/m],geometry.swingarm_pivot[1] [m],aerodynamics.lift_area [m^2],tyres.rear.slip_stiffness [N],tyres.rear.rolling_resistance [1],suspension.front.friction [N],status,'
case "$(head -n 1 "$tmp/units/sweep.csv")" in
    "$want"*) ;;
    *) echo "FAIL: parameter columns without their units: $(head -n 1 "$tmp/units/sweep.csv" | cut -c 1-220)"; fail=1 ;;
esac
grep -q '"path": "suspension.front.damping", "unit": "N s/m"' "$tmp/units/sweep.json" || { echo "FAIL: sweep.json lacks the unit"; fail=1; }
# the unit is the schema's: the same as in the schema's error for a bad value of the key
"$rc" sweep "$veh" --set suspension.front.damping=-1,1 --mission "$ms/urban.yaml" -o "$tmp/bad" 2>"$tmp/err"
grep -q "(damping coefficient in N s/m)" "$tmp/err" || { echo "FAIL: the schema's damping description changed"; cat "$tmp/err"; fail=1; }

# GNU parallel runs the shards as separate processes
if command -v parallel >/dev/null 2>&1; then
    parallel --will-cite -j 2 "$rc" sweep "$veh" $two $missions -o "$tmp/p{}" --shard {}/4 --jobs 1 ::: 1 2 3 4 \
        || { echo "FAIL: parallel"; fail=1; }
    run "merge parallel" "$rc" merge "$tmp/p1" "$tmp/p2" "$tmp/p3" "$tmp/p4" -o "$tmp/pm"
    same "GNU parallel shards vs whole" "$tmp/j1" "$tmp/pm"
else
    echo "SKIP: GNU parallel not installed (Debian package parallel)"
fi

# bad input: status 2, a message that says what was expected, nothing written
bad() { # expected message, command...
    want=$1; shift
    rm -rf "$tmp/bad"
    "$@" >"$tmp/out" 2>"$tmp/err"
    got=$?
    [ "$got" -eq 2 ] || { echo "FAIL: '$want': exit status $got, expected 2"; cat "$tmp/err"; fail=1; }
    grep -qF -- "$want" "$tmp/err" || { echo "FAIL: expected '$want' in:"; cat "$tmp/err"; fail=1; }
    # said once (issue 9: no repeated text), not once per swept value
    [ "$(grep -cF -- "$want" "$tmp/err")" -le 1 ] || { echo "FAIL: '$want' repeated:"; cat "$tmp/err"; fail=1; }
    [ -e "$tmp/bad" ] && { echo "FAIL: '$want': output written"; fail=1; }
}
S="$rc sweep $veh --mission $ms/urban.yaml -o $tmp/bad"
bad "suspension.front.dampign: expected a known key (did you mean 'damping'?)" $S --set suspension.front.dampign=1:2:2
bad "--set suspension.front.dampign=1:2:2: error:" $S --set suspension.front.dampign=1:2:2
bad "name: expected a numeric key of the vehicle schema" $S --set name=1,2
bad "suspension.front: expected a numeric key of the vehicle schema, found a mapping" $S --set suspension.front=1,2
bad "geometry.swingarm_pivot: expected an index from 0 to 1, found [2]" $S --set "geometry.swingarm_pivot[2]=1,2"
bad "expected a range LO:HI:N, found '500:1000'" $S --set suspension.front.damping=500:1000
bad "expected a finite decimal number, found 'x'" $S --set suspension.front.damping=500:x:3
bad "expected a finite decimal number, found '0x10'" $S --set suspension.front.damping=0x10,500
bad "expected a finite decimal number, found ' 5'" $S --set "suspension.front.damping= 5,500"
bad "suspension.rear.curve: expected a sequence to index with [2], found no 'curve' in the vehicle" \
    $S --set "suspension.rear.curve[2][1]=900,1000"
bad "expected PATH=LO:HI:N or PATH=v1,v2,..." $S --set suspension.front.damping
bad "expected distinct values" $S --set suspension.front.damping=500,500
bad "expected a non-negative number (damping coefficient in N s/m), found -100" $S --set suspension.front.damping=-100:100:3
bad "expected a positive number (mass in kg), found 0" $S --set bodies.frame.mass=0,10
bad "(an empty grid)" $S --set suspension.front.damping=500:1000:0
bad "expected a grid of at most 1000000 designs (--allow-large for more)" $S --set suspension.front.damping=500:1000:1000 --set suspension.rear.damping=900:1800:1001
bad "expected more than the sum of the wheel radii" $S --set geometry.wheelbase=0.5,1.3 --set wheels.front.radius=0.28,0.3
bad "expected each parameter once" $S --set suspension.front.damping=1,2 --set suspension.front.damping=3,4
bad "--shard: expected K/N with 1 <= K <= N, found '0/3'" $S --set suspension.front.damping=1,2 --shard 0/3
bad "--shard: expected K/N with 1 <= K <= N, found '4/3'" $S --set suspension.front.damping=1,2 --shard 4/3
bad "--shard: expected K/N with 1 <= K <= N, found '1/x'" $S --set suspension.front.damping=1,2 --shard 1/x
# the work estimate of analyze before any design (the mission weights once): --df 1e-4 to 20 Hz is
# 200001 points x 4 missions, 2.1e8 quadrature terms, beyond RC_WORK_LIMIT 5e7 (as in cli.sh)
bad "or --allow-large" "$rc" sweep "$veh" --set suspension.front.damping=1,2 $missions --df 1e-4 -o "$tmp/bad"
# --allow-large lifts the limit (one design of the 1001000 computed, as a shard)
run "allow-large" "$rc" sweep "$veh" --mission "$ms/urban.yaml" -o "$tmp/large" --set suspension.front.damping=500:1000:1000 \
    --set suspension.rear.damping=900:1800:1001 --allow-large --shard 1001000/1001000
[ "$(wc -l < "$tmp/large/sweep.csv")" -eq 2 ] || { echo "FAIL: allow-large shard rows"; fail=1; }
# a bad vehicle file: its file:line:col
bad "$src/tests/data/bad/" "$rc" sweep "$(ls "$src"/tests/data/bad/*.yaml | head -n 1)" --set suspension.front.damping=1,2 -o "$tmp/bad"
M="$rc merge -o $tmp/bad"
bad "missing shard 2 of 3" $M "$tmp/j1.sh1" "$tmp/j1.sh3"
bad "expected each shard once, found shard 1 again" $M "$tmp/j1.sh1" "$tmp/j1.sh1" "$tmp/j1.sh2" "$tmp/j1.sh3"
bad "found no shard.json" $M "$tmp/j1"
run "foreign shard" "$rc" sweep "$veh" --set suspension.front.damping=500:1000:5 --set suspension.rear.damping=900,1350,1801 \
    $missions -o "$tmp/foreign" --shard 2/3
bad "expected a shard of the same sweep as" $M "$tmp/j1.sh1" "$tmp/foreign" "$tmp/j1.sh3"
# a mission's CSV speed log is an input too: shards computed with another log (same mission
# file, one speed changed) are refused, shards with the same log merge
mkdir -p "$tmp/logA" "$tmp/logB"
for d in logA logB; do cp "$src/tests/data/missions/log.yaml" "$src/tests/data/missions/speeds.csv" "$tmp/$d/"; done
awk -F, 'NR == 3 { $2 = $2 + 0.5 } 1' OFS=, "$src/tests/data/missions/speeds.csv" > "$tmp/logB/speeds.csv"
cmp -s "$tmp/logA/speeds.csv" "$tmp/logB/speeds.csv" && { echo "FAIL: the edited speed log is unchanged"; fail=1; }
L="--set suspension.front.damping=500,1000"
run "log shard 1/2" "$rc" sweep "$veh" $L --mission "$tmp/logA/log.yaml" -o "$tmp/logsh1" --shard 1/2 --jobs 1
run "log shard 2/2" "$rc" sweep "$veh" $L --mission "$tmp/logA/log.yaml" -o "$tmp/logsh2" --shard 2/2 --jobs 1
run "log shard 2/2, other log" "$rc" sweep "$veh" $L --mission "$tmp/logB/log.yaml" -o "$tmp/logsh2b" --shard 2/2 --jobs 1
grep -q '"speed_log_fnv1a64"' "$tmp/logsh1/shard.json" || { echo "FAIL: shard.json does not record the speed log's hash"; fail=1; }
run "merge, same speed log" "$rc" merge "$tmp/logsh1" "$tmp/logsh2" -o "$tmp/logm"
bad "expected a shard of the same sweep as" $M "$tmp/logsh1" "$tmp/logsh2b"
cp -r "$tmp/j1.sh2" "$tmp/cut" && head -n 3 "$tmp/j1.sh2/sweep.csv" > "$tmp/cut/sweep.csv"
bad "(an incomplete shard)" $M "$tmp/j1.sh1" "$tmp/cut" "$tmp/j1.sh3"
cp -r "$tmp/j1.sh2" "$tmp/trunc" && head -c -20 "$tmp/j1.sh2/sweep.csv" > "$tmp/trunc/sweep.csv"
bad "an incomplete or edited shard" $M "$tmp/j1.sh1" "$tmp/trunc" "$tmp/j1.sh3"

[ $fail -eq 0 ] && echo "sweep: all checks passed"
exit $fail
