#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Run the libFuzzer harnesses of a -Dfuzz=true build for a fixed number of
# executions each (CI), or as long a campaign as asked:
#   tests/fuzz/run.sh BUILD_DIR RUNS [NAME ...]      (RUNS -1: until stopped)
# RC_FUZZ_ARGS adds libFuzzer options (e.g. -max_total_time=SECONDS).
# The corpus grows in BUILD_DIR/fuzz-corpus/NAME (seeded from the files below);
# a crash, timeout or out-of-memory input is written to BUILD_DIR/fuzz-artifacts/
# and ends the run with status 1: copy it into tests/fuzz/regressions/NAME/.
set -eu
build=$1; runs=$2; shift 2
src=$(cd "$(dirname "$0")/../.." && pwd)
names=${*:-vehicle mission speed_log template thresholds rig uff}
seeds() {
    case $1 in
    vehicle) echo "$src/vehicles $src/tests/data $src/tests/data/bad" ;;
    mission) echo "$src/vehicles/missions $src/tests/data/missions $src/tests/data/bad-missions" ;;
    speed_log) echo "$src/tests/data/missions $src/tests/data/bad-missions" ;;
    template) echo "$src/templates $src/tests/data/bad-templates" ;;
    thresholds) echo "$src/tests/data/bad-thresholds" ;;
    rig) echo "$src/tests/data/rig $src/tests/data/bad-rig" ;;
    uff) echo "$src/tests/data/rig $src/tests/data/bad-rig $src/tests/fuzz/seeds/uff" ;;
    esac
}
mkdir -p "$build/fuzz-artifacts"
for n in $names; do
    corpus="$build/fuzz-corpus/$n"
    mkdir -p "$corpus"
    # seeds: every shipped and test file of the kind, except the budget tests
    # (alias bombs, 4097 keys: 0.5 s each under ASan, they would dominate the
    # campaign; the normal suite runs them, and the fuzzer still mutates aliases)
    [ "$n" = thresholds ] && cp "$src/vehicles/thresholds.yaml" "$corpus/seed-thresholds.yaml"
    for d in $(seeds "$n") "$src/tests/fuzz/regressions/$n"; do
        [ -d "$d" ] || continue
        for f in "$d"/*; do
            case $f in *bomb*|*many-keys*|*.expected) continue ;; esac
            [ -f "$f" ] && cp "$f" "$corpus/seed-$(basename "$f")"
        done
    done
    # -max_len 8 KiB: twice the largest shipped file; -timeout 10 s per input and
    # -rss_limit_mb 2048: the budget of issue 9's checks
    start=$(date +%s)
    # shellcheck disable=SC2086 # RC_FUZZ_ARGS: options split on blanks
    "$build/tests/fuzz/fuzz_$n" -runs="$runs" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="$build/fuzz-artifacts/$n-" -print_final_stats=1 ${RC_FUZZ_ARGS:-} \
        "$corpus" 2>"$build/fuzz-$n.log" || {
        echo "fuzz_$n: FAILED (see $build/fuzz-$n.log and $build/fuzz-artifacts/)"; tail -n 30 "$build/fuzz-$n.log"; exit 1; }
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz-$n.log")
    echo "fuzz_$n: $execs executions in $(($(date +%s) - start)) s, no crash, timeout or out-of-memory"
done
