#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Trim failures say what they found and name the key behind it at its
# file:line:col (src/model/trim_check.c, src/cli/trim_hint.c): each vehicle of
# tests/data/trim/ gives exactly the stderr of its .expected file and exit 3
# (numerical failure, `ridecomfort --help`) from `modes`, and `analyze` on it
# exits 3 and writes nothing. Then the brief's case itself: a copy of
# vehicles/scooter150.yaml with the front stiffness written as 17.65 (kN/m)
# names that line of the copy. The commands that analyse a vehicle file give
# the same note: compare (the file as base and as variant), sweep (the file as
# base), optimize (no design of the file trims), fit (the start vehicle), each
# exit 3; a sweep or optimize design whose override fails names the override
# (path=value), not a file line.
# Usage: trim_hint.sh RIDECOMFORT SOURCE_DIR
set -u
case $1 in /*) rc=$1 ;; *) rc=$PWD/$1 ;; esac  # meson passes it relative to the build tree
cd "$2" || exit 1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for v in tests/data/trim/*.yaml; do
    want=${v%.yaml}.expected
    "$rc" modes "$v" >/dev/null 2>"$tmp/err"
    status=$?
    [ "$status" -eq 3 ] || { echo "FAIL: modes $v: exit $status, expected 3"; fail=1; }
    diff "$want" "$tmp/err" || { echo "FAIL: modes $v: stderr differs from $want"; fail=1; }
    "$rc" analyze "$v" --mission vehicles/missions/urban.yaml -o "$tmp/out" >/dev/null 2>"$tmp/err"
    status=$?
    [ "$status" -eq 3 ] || { echo "FAIL: analyze $v: exit $status, expected 3"; fail=1; }
    grep -q "$(sed -n 2p "$want" | cut -d' ' -f1-3)" "$tmp/err" || { echo "FAIL: analyze $v: no note"; cat "$tmp/err"; fail=1; }
    [ ! -e "$tmp/out" ] || { echo "FAIL: analyze $v wrote $tmp/out"; fail=1; }
    note=$(sed -n 2p "$want")  # FILE:L:C: note: KEY = VALUE UNIT: the likely cause
    for c in "compare $v vehicles/scooter150.yaml" "compare vehicles/scooter150.yaml $v" \
        "sweep $v --set suspension.front.damping=500,1500" \
        "optimize $v --vary suspension.front.damping=500:1500 --minimize I0" \
        "fit $v --frf vehicles/rig/scooter150-rig.yaml --vary suspension.front.damping=500:1500"; do
        case $c in fit*) ms= ;; *) ms="--mission vehicles/missions/urban.yaml" ;; esac
        rm -rf "$tmp/out"
        # shellcheck disable=SC2086
        "$rc" $c $ms -q -o "$tmp/out" >/dev/null 2>"$tmp/err"
        status=$?
        [ "$status" -eq 3 ] || { echo "FAIL: $c: exit $status, expected 3"; fail=1; }
        grep -qxF "$note" "$tmp/err" || { echo "FAIL: $c: not the note of $want"; cat "$tmp/err"; fail=1; }
        [ ! -e "$tmp/out" ] || { echo "FAIL: $c wrote $tmp/out"; fail=1; }
    done
done
# designs whose override fails: named by the override, not by a line of the file
rm -rf "$tmp/out"
"$rc" sweep vehicles/scooter150.yaml --set suspension.front.stiffness=17650,17.65 --mission vehicles/missions/urban.yaml \
    -o "$tmp/out" >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 0 ] || { echo "FAIL: sweep with a failing override: exit $status, expected 0"; fail=1; }
grep -qx "ridecomfort: note: 1 of 2 designs did not trim (status no_trim in sweep.csv); the first is design 1:" "$tmp/err" ||
    { echo "FAIL: sweep: the designs that did not trim are not counted"; cat "$tmp/err"; fail=1; }
grep -q "^override suspension.front.stiffness=17.65: note: suspension.front.stiffness = 17.65 N/m: looks like kN/m where N/m is expected: 17.65 kN/m is 17650 N/m" "$tmp/err" ||
    { echo "FAIL: sweep: the failing override is not named"; cat "$tmp/err"; fail=1; }
grep -q "scooter150.yaml:[0-9]*:[0-9]*: note" "$tmp/err" && { echo "FAIL: sweep: a file line for an override's key"; fail=1; }
rm -rf "$tmp/out"
"$rc" optimize vehicles/scooter150.yaml --vary suspension.rear.stiffness=1000:2000 --minimize I0 \
    --mission vehicles/missions/urban.yaml -q -o "$tmp/out" >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 3 ] || { echo "FAIL: optimize with no design that trims: exit $status, expected 3"; fail=1; }
grep -q "^override suspension.rear.stiffness=[0-9.]*: note: suspension.rear.stiffness = [0-9.]* N/m: too soft for the load of about [0-9]* N on the rear spring" "$tmp/err" ||
    { echo "FAIL: optimize: the failing override is not named"; cat "$tmp/err"; fail=1; }
grep -q "scooter150.yaml:[0-9]*:[0-9]*: note" "$tmp/err" && { echo "FAIL: optimize: a file line for an override's key"; fail=1; }
# the brief's case: vehicles/scooter150.yaml copied with 17.65 for 17650 N/m
sed 's/^\(    stiffness: \)17650 /\117.65 /' vehicles/scooter150.yaml >"$tmp/scooter-kn.yaml"
line=$(grep -n '^    stiffness: 17.65 ' "$tmp/scooter-kn.yaml" | cut -d: -f1)
[ -n "$line" ] || { echo "FAIL: the front stiffness of vehicles/scooter150.yaml is not 17650"; exit 1; }
"$rc" modes "$tmp/scooter-kn.yaml" >/dev/null 2>"$tmp/err"
status=$?
[ "$status" -eq 3 ] || { echo "FAIL: modes scooter-kn: exit $status, expected 3"; fail=1; }
grep -q "^$tmp/scooter-kn.yaml:$line:16: note: suspension.front.stiffness = 17.65 N/m: looks like kN/m where N/m is expected: 17.65 kN/m is 17650 N/m" "$tmp/err" ||
    { echo "FAIL: scooter-kn: the key and its file:line:col are not named"; cat "$tmp/err"; fail=1; }
grep -q "static sag beyond the stroke: the front spring" "$tmp/err" || { echo "FAIL: scooter-kn: what the trim found"; fail=1; }
[ $fail -eq 0 ] && echo "trim failures: $(ls tests/data/trim/*.yaml | wc -l) vehicles (modes, analyze, compare, sweep, optimize, fit), the copy of scooter150 and two overrides named their keys"
exit $fail
