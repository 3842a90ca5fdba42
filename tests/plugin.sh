#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The OSMesa renderer is a plugin: commands without 3D never load OSMesa,
# `animate` loads it, and a missing plugin is the named error
# `no OpenGL context` (exit 1, nothing written).
# Usage: plugin.sh RIDECOMFORT SOURCE_DIR
set -u
rc=$1
src=$2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
v="$src/vehicles/scooter150.yaml"

LD_DEBUG=files "$rc" modes "$v" >/dev/null 2>"$tmp/modes.ld" || { echo "FAIL: modes"; fail=1; }
grep -q 'libcairo' "$tmp/modes.ld" || { echo "FAIL: LD_DEBUG=files lists no libraries (check broken)"; fail=1; }
grep -q 'OSMesa\|ridecomfort-render' "$tmp/modes.ld" && { echo "FAIL: modes loads the renderer"; fail=1; }

LD_DEBUG=files "$rc" animate "$v" --mode bounce --frames 8 --size 160x90 -o "$tmp/anim" >/dev/null 2>"$tmp/anim.ld" ||
    { echo "FAIL: animate"; grep -v '^ *[0-9]*:' "$tmp/anim.ld"; fail=1; }
grep -q 'ridecomfort-render.so' "$tmp/anim.ld" && grep -q 'libOSMesa' "$tmp/anim.ld" ||
    { echo "FAIL: animate did not load the plugin and OSMesa"; fail=1; }
[ -s "$tmp/anim/modes/bounce.gif" ] || { echo "FAIL: animate wrote no bounce.gif"; fail=1; }

RIDECOMFORT_PLUGIN_DIR="$tmp/none" "$rc" animate "$v" --frames 8 -o "$tmp/anim2" >/dev/null 2>"$tmp/err"
st=$?
[ $st -eq 1 ] || { echo "FAIL: animate without plugin: status $st, expected 1"; fail=1; }
grep -q '^ridecomfort: error: no OpenGL context: renderer plugin not found: ' "$tmp/err" ||
    { echo "FAIL: animate without plugin: message"; cat "$tmp/err"; fail=1; }
[ -e "$tmp/anim2" ] && { echo "FAIL: animate without plugin wrote $tmp/anim2"; fail=1; }

exit $fail
