#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# `meson install --destdir`, then move the installed tree elsewhere (it must
# be relocatable), build examples/modes_i0.c against the installed
# ridecomfort.pc with `pkg-config --cflags --libs`, run it and compare its
# numbers with the installed `ridecomfort` command, and run the installed
# `ridecomfort report` from a folder outside the source tree with the
# installed data only.
# Usage: install.sh BUILD_DIR SOURCE_DIR
set -u
unset LD_LIBRARY_PATH   # meson test points it at the build tree
build=$1
src=$2
fail=0
tmp=$(mktemp -d /tmp/rc-install.XXXXXX)   # outside the build and source trees
trap 'rm -rf "$tmp"' EXIT
die() { echo "FAIL: $*"; exit 1; }

DESTDIR="$tmp/dest" meson install -C "$build" --no-rebuild --quiet >"$tmp/install.log" 2>&1 ||
    { cat "$tmp/install.log"; die "meson install --destdir"; }
pc=$(find "$tmp/dest" -name ridecomfort.pc | head -n 1)
[ -n "$pc" ] || die "no ridecomfort.pc installed"
prefix=$(pkg-config --variable=prefix "$pc")
[ -d "$tmp/dest$prefix" ] || die "prefix $prefix not under the destdir"
# relocatable: move the whole installed prefix
mv "$tmp/dest$prefix" "$tmp/moved"
rm -rf "$tmp/dest"
p="$tmp/moved"
pc=$(find "$p" -name ridecomfort.pc | head -n 1)
pcdir=$(dirname "$pc")
export PKG_CONFIG_PATH="$pcdir"
pkgconf() { pkg-config --define-variable=prefix="$p" "$@" ridecomfort; }
libdir=$(pkgconf --variable=libdir)
datadir=$(pkgconf --variable=datadir)
exe="$p/bin/ridecomfort"

# what is installed
for f in "$p/include/ridecomfort/ridecomfort.h" "$p/include/ridecomfort/version.h" "$exe" \
         "$datadir/templates/design-review.yaml" "$datadir/templates/summary.yaml" \
         "$datadir/vehicles/scooter150.yaml" "$datadir/vehicles/missions/urban.yaml" \
         "$datadir/results.schema.json"; do
    [ -e "$f" ] || { echo "FAIL: not installed: ${f#$p/}"; fail=1; }
done
[ -e "$p/include/ridecomfort/plot.h" ] && { echo "FAIL: private plot.h installed"; fail=1; }
soname=$(readelf -d "$libdir/libridecomfort.so" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$soname" = "libridecomfort.so.0" ] || { echo "FAIL: soname '$soname'"; fail=1; }
grep -q '^Requires.private:.*gsl' "$pc" || { echo "FAIL: Requires.private lacks gsl"; fail=1; }

# the example, built against the installed headers and library only
cc -std=c11 -Wall -Wextra -Werror ${RC_EXAMPLE_CFLAGS:-} "$src/examples/modes_i0.c" $(pkgconf --cflags --libs) -o "$tmp/modes_i0" ||
    die "examples/modes_i0.c does not build with pkg-config --cflags --libs ridecomfort"
mkdir "$tmp/work" && cd "$tmp/work" || exit 1
LD_LIBRARY_PATH="$libdir" "$tmp/modes_i0" >"$tmp/example.out" 2>"$tmp/example.err" ||
    { cat "$tmp/example.err"; die "modes_i0 failed"; }
ver=$("$exe" --version | sed -n 's/^ridecomfort //p')
grep -qx "ridecomfort $ver" "$tmp/example.out" || { echo "FAIL: example version is not the command's ($ver)"; fail=1; }

# the same numbers from the installed command (independent path: CLI, JSON)
"$exe" modes --json "$datadir/vehicles/scooter150.yaml" >"$tmp/modes.json" || die "installed modes"
"$exe" analyze "$datadir/vehicles/scooter150.yaml" --mission "$datadir/vehicles/missions/urban.yaml" \
    -o "$tmp/an" >/dev/null 2>&1 || die "installed analyze"
python3 - "$tmp/example.out" "$tmp/modes.json" "$tmp/an/results.json" <<'PY' || fail=1
import json, sys
out = open(sys.argv[1]).read().split('\n')
modes = {l.split(None, 5)[5]: float(l.split()[1]) for l in out if l.startswith('mode ')}
i0 = [float(l.split()[-1]) for l in out if l.startswith('mission ')]
cli = {m['name']: m['frequency_hz'] for m in json.load(open(sys.argv[2]))['modes'] if not m['overdamped']}
res = json.load(open(sys.argv[3]))
cli_i0 = res['missions'][0]['I0']
bad = 0
# same library, same inputs: agreement to the printed digits (rtol 1e-6)
if set(modes) != set(cli) or not cli:
    print('FAIL: example modes', sorted(modes), 'command', sorted(cli)); bad = 1
for k, f in cli.items():
    g = modes.get(k)
    if g is None or abs(g - f) > 1e-6 * f:
        print(f'FAIL: mode {k}: example {g} Hz, command {f} Hz'); bad = 1
if len(i0) != 1 or abs(i0[0] - cli_i0) > 1e-6 * cli_i0:
    print(f'FAIL: example I0 {i0}, analyze {cli_i0}'); bad = 1
sys.exit(bad)
PY

# the installed report, run outside the source tree, finds the installed template
"$exe" report --help >"$tmp/help" 2>&1
tr -d '\n ' <"$tmp/help" | grep -q "$(echo "$datadir/templates/design-review.yaml" | tr -d ' ')" ||
    { echo "FAIL: report's default template is not the installed one"; grep -A2 template "$tmp/help"; fail=1; }
"$exe" report "$datadir/vehicles/scooter150.yaml" --date 2026-01-01 -o "$tmp/work/rep" >"$tmp/rep.out" 2>"$tmp/rep.err" ||
    { cat "$tmp/rep.err"; echo "FAIL: installed report"; fail=1; }
[ -s "$tmp/work/rep/report.pdf" ] && [ -s "$tmp/work/rep/results.json" ] ||
    { echo "FAIL: installed report wrote no report.pdf/results.json"; fail=1; }
grep -q "$src" "$tmp/work/rep/results.json" && { echo "FAIL: results.json names the source tree"; fail=1; }

# RIDECOMFORT_DATA_DIR overrides the installed data
RIDECOMFORT_DATA_DIR="$tmp/nodata" "$exe" report "$datadir/vehicles/scooter150.yaml" -o "$tmp/work/rep2" \
    >/dev/null 2>"$tmp/override.err"
st=$?
[ $st -eq 2 ] && grep -q "$tmp/nodata/templates/design-review.yaml" "$tmp/override.err" ||
    { echo "FAIL: RIDECOMFORT_DATA_DIR not used (status $st)"; cat "$tmp/override.err"; fail=1; }
[ -e "$tmp/work/rep2" ] && { echo "FAIL: output written on a missing template"; fail=1; }

exit $fail
