#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Physical plausibility of speeds and frequencies (include/ridecomfort/mission.h:
# a speed above RC_MIN_SPEED_MPS = 0.5 m/s and at most RC_MAX_SPEED_MPS = 100 m/s,
# a frequency at most RC_MAX_FREQ_HZ = 100 Hz): every command's --speed and
# --fmax outside them is exit 2 naming the option; a template's or mission's
# value outside them is exit 2 at its file:line:col; nothing is written.
# Usage: plausibility.sh RIDECOMFORT SOURCE_DIR
set -u
case $1 in /*) rc=$1 ;; *) rc=$PWD/$1 ;; esac
cd "$2" || exit 1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
v=vehicles/scooter150.yaml
urban=vehicles/missions/urban.yaml
check() { # expected-stderr-pattern, command...
    pat=$1; shift
    "$rc" "$@" -o "$tmp/out" >/dev/null 2>"$tmp/err"
    status=$?
    [ "$status" -eq 2 ] || { echo "FAIL: $*: exit $status, expected 2"; fail=1; }
    grep -Eq -- "$pat" "$tmp/err" || { echo "FAIL: $*: stderr lacks '$pat'"; cat "$tmp/err"; fail=1; }
    [ ! -e "$tmp/out" ] || { echo "FAIL: $* wrote its output"; rm -rf "$tmp/out"; fail=1; }
    n=$((n + 1))
}
n=0
low="expected a number above 0.5, at most 100, found '0.1'"
for c in analyze; do check "^ridecomfort $c: error: --speed: $low" $c $v --mission $urban --speed 0.1; done
check "^ridecomfort fit: error: --speed: $low" fit $v --frf vehicles/rig/scooter150-rig.yaml \
    --vary suspension.front.damping=200:3000 --speed 0.1
check "^ridecomfort sweep: error: --speed: $low" sweep $v --set suspension.front.damping=400:800:2 --speed 0.1
check "^ridecomfort compare: error: --speed: $low" compare $v --speed 0.1
check "^ridecomfort optimize: error: --speed: $low" optimize $v --vary suspension.front.damping=400:800 \
    --minimize I0 --speed 0.1
check "^ridecomfort animate: error: --speed: expected a number above 0.5, at most 100, found '1e-9'" animate $v --speed 1e-9
check "^ridecomfort analyze: error: --speed: expected a number above 0.5, at most 100, found '101'" analyze $v \
    --mission $urban --speed 101
check "^ridecomfort analyze: error: --fmax: expected a number above 0, at most 100, found '1e4'" analyze $v \
    --mission $urban --fmax 1e4
check "^ridecomfort sweep: error: --fmax: expected a number above 0, at most 100, found '1e4'" sweep $v \
    --set suspension.front.damping=400:800:2 --fmax 1e4
# files: the templates' and the missions' values at their file:line:col
t=tests/data/bad-templates
check "^$t/implausible-speed.yaml:2:12: error: frf_speed: expected a speed above 0.5 m/s" report $v --template $t/implausible-speed.yaml
grep -q "^$t/implausible-speed.yaml:6:21: error: sections\[0\].speeds\[2\]: .*found 250 m/s" "$tmp/err" || { echo "FAIL: speeds[2]"; fail=1; }
grep -q "^$t/implausible-speed.yaml:9:12: error: sections\[1\].speed: .*found 1e-09 m/s" "$tmp/err" || { echo "FAIL: speed"; fail=1; }
check "^$t/implausible-frequency.yaml:5:20: error: sections\[0\].frequency\[1\]: expected at most 100 Hz" report $v --template $t/implausible-frequency.yaml
grep -q "^$t/implausible-frequency.yaml:8:24: error: sections\[1\].nyquist_frequency: expected at most 100 Hz" "$tmp/err" || { echo "FAIL: nyquist_frequency"; fail=1; }
m=tests/data/bad-missions
check "^$m/speed-too-low.yaml:[0-9]+:[0-9]+: error: speed.min: expected a lowest speed above 0.5 m/s" analyze $v --mission $m/speed-too-low.yaml
check "^$m/fmax-too-high.yaml:[0-9]+:[0-9]+: error: .*expected at most 100 Hz" analyze $v --mission $m/fmax-too-high.yaml
[ $fail -eq 0 ] && echo "$n implausible speeds and frequencies refused with exit 2, nothing written"
exit $fail
