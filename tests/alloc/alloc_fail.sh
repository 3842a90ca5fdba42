#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Allocation-failure sweep (a -Dalloc_fail=true build): the Nth allocation of
# our code fails, for N over the allocations of a run (counted first with
# RC_ALLOC_COUNT=1): densely (every N) up to DENSE, then every STRIDE-th, and
# with LOADERS=f,g,... also every allocation made inside those exported
# functions (found with RC_ALLOC_IN, see alloc_fail.c), e.g. every allocation
# of the thresholds loader in a compare swept with a stride.
# Each N must give exit 1 with exactly one error line, the CLI's
# "ridecomfort[ COMMAND]: error: [NAME: ]out of memory", no crash, and leave the
# output directory as the previous complete result with nothing beside it and
# no file in TMPDIR.
# With LEAKS=K (and valgrind installed) K of the points, spread evenly over
# the allocation numbers (the first N at or after total (2j-1)/(2K), j = 1..K),
# also run under memcheck (--leak-check=full, definite leaks are errors,
# tests/valgrind.supp): a leak or an invalid access on the failure path is a
# failure.
# Usage: alloc_fail.sh RIDECOMFORT-ALLOCFAIL SOURCE_DIR COMMAND [DENSE STRIDE]
#   COMMAND: analyze (loading, analysis, results), log (analyze with a
#   speed-log mission), report (also the template and the report), animate
#   (the four oscillating modes and the bump response, 8 frames at 160x90), compare (two
#   vehicles, the thresholds file), sweep (2 x 2 designs, wheelbase and damping,
#   so trims, linearisations and FRFs in the engine, and for 1.40 m the
#   mission series of a lattice wheelbase), optimize (two parameters,
#   30 designs through the engine, the convergence figure and the compare sheet), frf (analyze of a rig test: the rig schema
#   and its UFF file) or frf-csv (a rig test whose FRFs are a CSV file: the
#   reference scooter's frf.csv written by analyze, as tests/rig/check_rig.py does)
set -u
rc=$1; src=$2; cmd=$3; dense=${4:-100000}; stride=${5:-1}
leaks=${LEAKS:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/tmpdir"
export TMPDIR="$tmp/tmpdir"
v="$src/vehicles/scooter150.yaml"
m="$src/vehicles/missions/urban.yaml"
run() {
    case $cmd in
    analyze) $vg "$rc" analyze "$v" --mission "$m" -o "$tmp/out" ;;
    log) $vg "$rc" analyze "$v" --mission "$src/tests/data/missions/replay.yaml" -o "$tmp/out" ;;
    report) $vg "$rc" report "$v" --mission "$m" --no-animations --date 2026-01-01 -q -o "$tmp/out" ;;
    animate) $vg "$rc" animate "$v" --frames 8 --size 160x90 -q -o "$tmp/out" ;;
    compare) $vg "$rc" compare "$v" "$src/vehicles/scooter150-soft-front.yaml" --mission "$m" \
        --thresholds "$src/vehicles/thresholds.yaml" --date 2026-01-01 -q -o "$tmp/out" ;;
    sweep) $vg "$rc" sweep "$v" --set geometry.wheelbase=1.30,1.40 --set suspension.rear.damping=900,1350 \
        --mission "$m" --jobs 1 -q -o "$tmp/out" ;;
    optimize) $vg "$rc" optimize "$v" --vary suspension.front.damping=300:1200 --vary suspension.rear.stiffness=12000:20000 \
        --minimize I0@urban --mission "$m" --max-evaluations 30 --date 2026-01-01 -q -o "$tmp/out" ;;
    frf) $vg "$rc" analyze --frf "$src/vehicles/rig/scooter150-rig.yaml" --mission "$m" -o "$tmp/out" ;;
    frf-csv) $vg "$rc" analyze --frf "$tmp/rig.yaml" --mission "$m" -o "$tmp/out" ;;
    *) echo "unknown command $cmd"; exit 1 ;;
    esac
}
vg=
if [ "$cmd" = frf-csv ]; then
    "$rc" analyze "$v" --mission "$m" -q -o "$tmp/model" || { echo "FAIL: analyze of $v"; exit 1; }
    wb=$(sed -n 's/.*"wheelbase_m": *\([0-9.e+-]*\).*/\1/p' "$tmp/model/results.json" | head -n 1)
    printf 'data: %s\nwheelbase: %s\nspeed: 20\n' "$tmp/model/frf.csv" "$wb" >"$tmp/rig.yaml"
fi
if [ "$leaks" -gt 0 ] && ! command -v valgrind >/dev/null; then
    echo "note: valgrind not installed: no leak check"; leaks=0
fi
memcheck="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite --suppressions=$src/tests/valgrind.supp"
leak_runs=0
run >/dev/null 2>&1 || { echo "FAIL: $cmd without injected failures"; exit 1; }
cp -a "$tmp/out" "$tmp/ref"
RC_ALLOC_COUNT=1 RC_ALLOC_IN=${LOADERS:-} run 2>"$tmp/count" >/dev/null
total=$(sed -n 's/^allocations: //p' "$tmp/count")
[ -n "$total" ] || { echo "FAIL: no allocation count"; exit 1; }
# the Ns to fail: dense, strided, and the loaders' allocations (ranges a-b,c)
awk -v t="$total" -v d="$dense" -v s="$stride" 'BEGIN { for (n = 1; n <= t; n += (n < d ? 1 : s)) print n }' >"$tmp/ns"
in_loaders=0
if [ -n "${LOADERS:-}" ]; then
    sed -n 's/^allocations in [^:]*: //p' "$tmp/count" | tr ',' '\n' |
        awk -F- 'NF { for (n = $1; n <= (NF > 1 ? $2 : $1); n++) print n }' >"$tmp/in"
    in_loaders=$(wc -l <"$tmp/in")
    [ "$in_loaders" -gt 0 ] || { echo "FAIL: no allocation inside $LOADERS"; exit 1; }
    cat "$tmp/in" >>"$tmp/ns"
fi
sort -n -u "$tmp/ns" -o "$tmp/ns"
# the one error line: "ridecomfort[ CMD]: error: out of memory", or with one
# name before it (an input file, a design, the output directory), never a
# staging path nor another status ("input/output error: ...: out of memory")
oom='^ridecomfort\( [a-z]*\)\{0,1\}: error: \([^:]*: \)\{0,1\}out of memory$'
fail=0; tried=0
next_leak=$([ "$leaks" -gt 0 ] && echo $((total / (2 * leaks))) || echo 0); leak_k=1
for n in $(cat "$tmp/ns"); do
    RC_ALLOC_FAIL=$n run >/dev/null 2>"$tmp/err"
    s=$?
    tried=$((tried + 1))
    if [ "$s" -ne 1 ] || [ "$(grep -c 'error' "$tmp/err")" -ne 1 ] || ! grep -q "$oom" "$tmp/err" ||
        grep -q '\.staging-' "$tmp/err"; then
        echo "FAIL: allocation $n of $total: exit $s: $(head -c 300 "$tmp/err")"; fail=1
    fi
    if ! diff -r "$tmp/ref" "$tmp/out" >/dev/null || ls -A "$tmp" | grep -q '^\.out\.\(staging\|old\)-'; then
        echo "FAIL: allocation $n: the output directory is not the previous complete result"; fail=1
    fi
    if [ -n "$(ls -A "$tmp/tmpdir")" ]; then
        echo "FAIL: allocation $n left temporary files: $(ls -A "$tmp/tmpdir" | head -3)"; fail=1
        rm -rf "$tmp/tmpdir"/* "$tmp/tmpdir"/.[!.]* 2>/dev/null
    fi
    if [ "$leaks" -gt 0 ] && [ "$leak_k" -le "$leaks" ] && [ "$n" -ge "$next_leak" ]; then
        leak_k=$((leak_k + 1)); next_leak=$((total * (2 * leak_k - 1) / (2 * leaks)))
        vg=$memcheck
        RC_ALLOC_FAIL=$n run >/dev/null 2>"$tmp/err"
        s=$?
        vg=
        leak_runs=$((leak_runs + 1))
        [ "$s" -ne 99 ] || { echo "FAIL: allocation $n under memcheck: $(grep -m 3 'definitely lost\|Invalid\|uninitialised' "$tmp/err")"; fail=1; }
    fi
done
echo "$cmd: $tried of $total allocations failed in turn (every one up to $dense, then every $stride-th$([ -n "${LOADERS:-}" ] && echo ", and all $in_loaders inside $LOADERS")), $leak_runs of them under memcheck: $([ $fail = 0 ] && echo "all clean 'out of memory', exit 1, output intact, no temporary file, no leak" || echo FAILURES)"
exit $fail
