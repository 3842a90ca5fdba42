#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Trim failures say what they found and name the key behind it at its
# file:line:col (src/model/trim_check.c, src/cli/trim_hint.c): each vehicle of
# tests/data/trim/ gives exactly the stderr of its .expected file and exit 3
# (numerical failure, `ridecomfort --help`) from `modes`, and `analyze` on it
# exits 3 and writes nothing. Then the brief's case itself: a copy of
# vehicles/scooter150.yaml with the front stiffness written as 17.65 (kN/m)
# names that line of the copy.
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
done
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
[ $fail -eq 0 ] && echo "trim failures: $(ls tests/data/trim/*.yaml | wc -l) vehicles and the copy of scooter150 named their keys"
exit $fail
