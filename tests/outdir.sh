#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# All-or-nothing output directories (src/output/output.h), on `report` or `fit`:
#   1. kill -9 at many points of a run: DIR is always the previous complete
#      result, and the next run removes what the killed one left;
#   2. SIGTERM: the run removes its own staging directory;
#   3. a second run on a locked DIR fails at once with a clear message (a run
#      in the background holds the lock from its start, fit and report alike),
#      in much less time than a run that does its work;
#   4. a full file system (a small tmpfs; needs mount, skipped with a message
#      otherwise): the error names the reason, DIR is intact, nothing is left;
#   5. a non-empty directory that is not a previous result is never replaced.
# Usage: outdir.sh RIDECOMFORT SOURCE_DIR [KILL_POINTS] [report|fit]
set -u
rc=$1
src=$2
points=${3:-12}
cmd=${4:-report}
fail=0
tmp=$(mktemp -d)
mnt=
cleanup() { [ -n "$mnt" ] && umount "$mnt" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
v="$src/vehicles/scooter150.yaml"
rig="$src/vehicles/rig/scooter150-rig.yaml"
invoke() { # how ("exec" or ""), dir: the command into dir
    case $cmd in
    report) $1 "$rc" report "$v" --no-animations --date 2026-01-01 -q -o "$2" ;;
    fit) $1 "$rc" fit "$v" --frf "$rig" --vary suspension.front.stiffness=8000:40000 \
        --vary suspension.front.damping=200:3000 --vary suspension.rear.stiffness=8000:40000 \
        --vary suspension.rear.damping=200:4000 --date 2026-01-01 -q -o "$2" ;;
    esac
}
case $cmd in report|fit) ;; *) echo "unknown command $cmd"; exit 1 ;; esac
report() { invoke "" "$1"; }
report_bg() { # dir: in the background, as the process $! itself (for kill)
    invoke exec "$1" >/dev/null 2>&1
}
leftovers() { # parent dir name: staging or old trees beside it
    ls -A "$1" | grep -E "^\.$2\.(staging|old)-" || true
}

# the reference result, and the duration of a second run
calc() { awk "BEGIN { print $1 }"; }
report "$tmp/ref" || { echo "FAIL: reference report"; exit 1; }
start=$(date +%s.%N)
report "$tmp/ref" || { echo "FAIL: second reference report"; exit 1; }
end=$(date +%s.%N)
duration=$(calc "$end - $start")
cp -a "$tmp/ref" "$tmp/out"
cp "$tmp/.ref.lock" "$tmp/.out.lock" 2>/dev/null
# the lock file names the directory it may replace: make it name the copy
stat -c '%d %i' "$tmp/out" >"$tmp/.out.lock"

# 1. kill -9 at `points` moments spread over one run's duration
i=1
killed=0
while [ "$i" -le "$points" ]; do
    delay=$(calc "$duration * $i / ($points + 1)")  # evenly over the run
    report_bg "$tmp/out" &
    pid=$!
    sleep "$delay"
    kill -9 "$pid" 2>/dev/null && killed=$((killed + 1))
    wait "$pid" 2>/dev/null
    if ! diff -r "$tmp/ref" "$tmp/out" >/dev/null; then
        echo "FAIL: kill -9 after ${delay}s: $tmp/out is not the previous complete result"; fail=1
    fi
    i=$((i + 1))
done
echo "kill -9 at $points points over ${duration}s: $killed runs killed mid-way, the directory was always complete"
report "$tmp/out" || { echo "FAIL: the run after the kills"; fail=1; }
[ -z "$(leftovers "$tmp" out)" ] || { echo "FAIL: left after the next run: $(leftovers "$tmp" out)"; fail=1; }
diff -r "$tmp/ref" "$tmp/out" >/dev/null || { echo "FAIL: the run after the kills differs from the reference"; fail=1; }

# 2. SIGTERM half-way: the run removes its staging directory itself
report_bg "$tmp/out" &
pid=$!
sleep "$(calc "$duration / 2")"
kill -TERM "$pid"
wait "$pid"
status=$?
[ "$status" -ne 0 ] || echo "note: the run finished before SIGTERM"
[ -z "$(leftovers "$tmp" out)" ] || { echo "FAIL: SIGTERM left $(leftovers "$tmp" out)"; fail=1; }
diff -r "$tmp/ref" "$tmp/out" >/dev/null || { echo "FAIL: SIGTERM: the directory is not complete"; fail=1; }

# 3. a second run on a directory being written fails at once: the first one
# holds the lock from its start (fit too: it locks before fitting). "At once":
# in less than half the time of a run that does its work (a bound relative to
# this machine's own run, so load and sanitizers scale both). On a loaded
# machine the background run may not have reached its lock yet, or a burst of
# load may slow the second one: up to 3 tries, one that meets every check passes.
locked_try() { # prints what failed, if anything
    report_bg "$tmp/out" &
    pid=$!
    sleep "$(calc "$duration / 4")"
    s0=$(date +%s.%N)
    report "$tmp/out" 2>"$tmp/err"
    status=$?
    s1=$(date +%s.%N)
    wait "$pid"
    [ "$status" -eq 1 ] || echo "second run on a locked directory: exit $status, expected 1"
    grep -q "being written by another ridecomfort run" "$tmp/err" || echo "lock message: $(cat "$tmp/err")"
    [ "$(calc "($s1 - $s0) < $duration / 2")" = 1 ] ||
        echo "the second run did not fail at once ($(calc "$s1 - $s0") s, a run takes $duration s)"
}
try=1
while :; do
    why=$(locked_try)
    [ -z "$why" ] && break
    [ "$try" -ge 3 ] && { echo "FAIL (3 tries): $why"; fail=1; break; }
    echo "note: locked-directory try $try: $why"
    try=$((try + 1))
done
diff -r "$tmp/ref" "$tmp/out" >/dev/null || { echo "FAIL: the locked-directory runs left an incomplete directory"; fail=1; }

# 5. someone else's directory is never replaced
mkdir "$tmp/mine" && echo data >"$tmp/mine/notes.txt"
report "$tmp/mine" 2>"$tmp/err"
[ $? -eq 1 ] && [ -f "$tmp/mine/notes.txt" ] || { echo "FAIL: a foreign directory was replaced"; fail=1; }

# 4. a full file system: 7 MiB holds one report (4.9 MB) but not a second
# beside it; for fit, 1.5 times its result
size=7m
[ "$cmd" = fit ] && size=$(( $(du -sk "$tmp/ref" | cut -f1) * 3 / 2 ))k
mkdir "$tmp/small"
if mount -t tmpfs -o size=$size tmpfs "$tmp/small" 2>/dev/null; then
    mnt="$tmp/small"
    report "$mnt/out" || { echo "FAIL: first report on the small tmpfs"; fail=1; }
    cp -a "$mnt/out" "$tmp/first"  # fit's fitted.yaml names the vehicle relative to DIR
    report "$mnt/out" 2>"$tmp/err"
    status=$?
    [ "$status" -eq 1 ] || { echo "FAIL: full disk: exit $status, expected 1"; fail=1; }
    grep -q "No space left on device" "$tmp/err" || { echo "FAIL: full disk: the reason is not named"; cat "$tmp/err"; fail=1; }
    diff -r "$tmp/first" "$mnt/out" >/dev/null || { echo "FAIL: full disk: the previous result was damaged"; fail=1; }
    [ -z "$(leftovers "$mnt" out)" ] || { echo "FAIL: full disk left $(leftovers "$mnt" out)"; fail=1; }
    echo "full tmpfs: $(head -n 1 "$tmp/err")"
else
    echo "skipped: the full-disk check needs 'mount -t tmpfs' (root), not permitted here"
fi
exit $fail
