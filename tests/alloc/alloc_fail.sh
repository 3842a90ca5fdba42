#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Allocation-failure sweep (a -Dalloc_fail=true build): the Nth allocation of
# our code fails, for N over every allocation of a run (counted first with
# RC_ALLOC_COUNT=1): densely (every N) up to DENSE, then every STRIDE-th.
# Each N must give exit 1 with "out of memory" on stderr, no crash, and leave
# the output directory as the previous complete result with nothing beside it.
# With LEAKS=K (and valgrind installed) every K-th point also runs under
# memcheck (--leak-check=full, definite leaks are errors, tests/valgrind.supp):
# a leak on the failure path is a failure.
# Usage: alloc_fail.sh RIDECOMFORT-ALLOCFAIL SOURCE_DIR COMMAND [DENSE STRIDE]
#   COMMAND: analyze (loading, analysis, results), report (also the template
#   and the report), animate (mode and forced-response GIFs, 8 frames at
#   160x90), compare (two vehicles, the thresholds file) or frf (analyze of a
#   rig test: the rig schema and its UFF file)
set -u
rc=$1; src=$2; cmd=$3; dense=${4:-100000}; stride=${5:-1}
leaks=${LEAKS:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
v="$src/vehicles/scooter150.yaml"
m="$src/vehicles/missions/urban.yaml"
run() {
    case $cmd in
    analyze) $vg "$rc" analyze "$v" --mission "$m" -o "$tmp/out" ;;
    report) $vg "$rc" report "$v" --mission "$m" --no-animations --date 2026-01-01 -q -o "$tmp/out" ;;
    animate) $vg "$rc" animate "$v" --frames 8 --size 160x90 -q -o "$tmp/out" ;;
    compare) $vg "$rc" compare "$v" "$src/vehicles/scooter150-soft-front.yaml" --mission "$m" \
        --thresholds "$src/vehicles/thresholds.yaml" --date 2026-01-01 -q -o "$tmp/out" ;;
    frf) $vg "$rc" analyze --frf "$src/vehicles/rig/scooter150-rig.yaml" --mission "$m" -o "$tmp/out" ;;
    *) echo "unknown command $cmd"; exit 1 ;;
    esac
}
vg=
if [ "$leaks" -gt 0 ] && ! command -v valgrind >/dev/null; then
    echo "note: valgrind not installed: no leak check"; leaks=0
fi
memcheck="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite --suppressions=$src/tests/valgrind.supp"
leak_runs=0
run >/dev/null 2>&1 || { echo "FAIL: $cmd without injected failures"; exit 1; }
cp -a "$tmp/out" "$tmp/ref"
total=$(RC_ALLOC_COUNT=1 run 2>&1 >/dev/null | sed -n 's/^allocations: //p')
[ -n "$total" ] || { echo "FAIL: no allocation count"; exit 1; }
fail=0; n=1; tried=0
while [ "$n" -le "$total" ]; do
    RC_ALLOC_FAIL=$n run >/dev/null 2>"$tmp/err"
    s=$?
    tried=$((tried + 1))
    if [ "$s" -ne 1 ] || ! grep -q "out of memory" "$tmp/err"; then
        echo "FAIL: allocation $n of $total: exit $s: $(head -c 300 "$tmp/err")"; fail=1
    fi
    if ! diff -r "$tmp/ref" "$tmp/out" >/dev/null || ls -A "$tmp" | grep -q '^\.out\.\(staging\|old\)-'; then
        echo "FAIL: allocation $n: the output directory is not the previous complete result"; fail=1
    fi
    if [ "$leaks" -gt 0 ] && [ $((tried % leaks)) -eq 0 ]; then
        vg=$memcheck
        RC_ALLOC_FAIL=$n run >/dev/null 2>"$tmp/err"
        s=$?
        vg=
        leak_runs=$((leak_runs + 1))
        [ "$s" -ne 99 ] || { echo "FAIL: allocation $n under memcheck: $(grep -m 3 'definitely lost\|Invalid\|uninitialised' "$tmp/err")"; fail=1; }
    fi
    if [ "$n" -lt "$dense" ]; then n=$((n + 1)); else n=$((n + stride)); fi
done
echo "$cmd: $tried of $total allocations failed in turn (every one up to $dense, then every $stride-th), $leak_runs of them under memcheck: $([ $fail = 0 ] && echo "all clean 'out of memory', exit 1, output intact, no leak" || echo FAILURES)"
exit $fail
