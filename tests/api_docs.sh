#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The API reference builds from the public headers without a single Doxygen
# warning (every compound and member documented; WARN_AS_ERROR in the Doxyfile).
# Usage: api_docs.sh DOXYFILE
set -u
command -v doxygen >/dev/null 2>&1 || { echo "SKIP: doxygen not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Write into a temporary directory so the test leaves the build tree alone.
{ cat "$1"; echo "OUTPUT_DIRECTORY = $tmp/out"; } >"$tmp/Doxyfile"
doxygen "$tmp/Doxyfile" >"$tmp/log" 2>"$tmp/warn"
st=$?
if [ -s "$tmp/warn" ] || [ $st -ne 0 ]; then
    echo "FAIL: doxygen exit $st, $(grep -c 'warning' "$tmp/warn") warnings:"
    cat "$tmp/warn"
    exit 1
fi
[ -s "$tmp/out/html/index.html" ] || { echo "FAIL: no html/index.html"; exit 1; }
echo "OK: API reference built without warnings"
