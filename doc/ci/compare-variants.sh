#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Compare every variant vehicle file (one with `extends:`) in a folder against
# its base with a thresholds file; one output folder per variant. The exit
# status is 4 if any threshold failed, else the first other failure's, else 0.
# With SUMMARY set (e.g. SUMMARY=$GITHUB_STEP_SUMMARY), every summary.md is
# appended to that file.
# Usage: compare-variants.sh RIDECOMFORT VEHICLES_DIR THRESHOLDS.yaml OUT_DIR
set -u
rc=$1 dir=$2 thresholds=$3 out=$4
status=0
found=0
for v in "$dir"/*.yaml; do
    base=$(sed -n 's/^extends:[[:space:]]*//p' "$v" | sed 's/[[:space:]]*#.*//; s/^"\(.*\)"$/\1/; s/^'"'"'\(.*\)'"'"'$/\1/')
    [ -n "$base" ] || continue
    found=$((found + 1))
    name=$(basename "$v" .yaml)
    "$rc" compare "$(dirname "$v")/$base" "$v" --thresholds "$thresholds" -o "$out/$name"
    s=$?
    if [ "$s" -eq 4 ] || [ "$status" -eq 0 ]; then [ "$s" -ne 0 ] && status=$s; fi
    if [ -n "${SUMMARY:-}" ] && [ -f "$out/$name/summary.md" ]; then cat "$out/$name/summary.md" >> "$SUMMARY"; fi
done
echo "compare-variants: $found variant(s) compared, exit status $status" >&2
exit $status
