#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CLI contract: exit statuses, diagnostics with file:line:col, JSON output.
# Usage: cli.sh RIDECOMFORT SOURCE_DIR
set -u
rc=$1
src=$2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# under the valgrind setup RC_TEST_FRAMES gives shorter animation loops
frames=${RC_TEST_FRAMES:-}

expect_status() { # want, description, command...
    want=$1; what=$2; shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"
    got=$?
    if [ "$got" -ne "$want" ]; then
        echo "FAIL: $what: exit status $got, expected $want"; cat "$tmp/err"; fail=1
    fi
}

# every bad input: status 2, first line "file:line:col: error: ...", nothing on stdout
for f in "$src"/tests/data/bad/*.yaml; do
    expect_status 2 "modes $(basename "$f")" "$rc" modes "$f"
    if ! head -n 1 "$tmp/err" | grep -Eq "^$f:[0-9]+:[0-9]+: error: "; then
        echo "FAIL: $(basename "$f"): first diagnostic lacks file:line:col"; head -n 3 "$tmp/err"; fail=1
    fi
    [ -s "$tmp/out" ] && { echo "FAIL: $(basename "$f"): output written on error"; fail=1; }
    expect_status 2 "linearize $(basename "$f")" "$rc" linearize "$f"
done
expect_status 2 "missing file" "$rc" modes "$tmp/none.yaml"
expect_status 2 "no arguments" "$rc"
expect_status 2 "unknown command" "$rc" frobnicate
expect_status 2 "bad speed" "$rc" modes "$src/vehicles/scooter150.yaml" --speed -3
expect_status 2 "non-numeric speed" "$rc" modes "$src/vehicles/scooter150.yaml" --speed fast
expect_status 2 "unknown option" "$rc" modes "$src/vehicles/scooter150.yaml" --sped 3
expect_status 0 "help" "$rc" --help
expect_status 0 "version" "$rc" --version
grep -q "^ridecomfort [0-9]" "$tmp/out" || { echo "FAIL: --version output"; fail=1; }

# one option parser: every subcommand's --help comes from its option table and
# lists units and defaults; --quiet/--verbose anywhere; bad values are status 2
for c in modes linearize analyze report animate; do
    expect_status 0 "$c --help" "$rc" "$c" --help
    grep -q "^Usage: ridecomfort $c " "$tmp/out" && grep -q -- "--quiet" "$tmp/out" && grep -q -- "--verbose" "$tmp/out" \
        || { echo "FAIL: $c --help lacks usage or the global options"; fail=1; }
done
"$rc" modes --help | grep -q -- "--speed V .*m/s (default: 20)" || { echo "FAIL: modes --help lacks unit and default"; fail=1; }
"$rc" analyze --help | grep -q -- "--df D .*Hz (default: 0.05)" || { echo "FAIL: analyze --help lacks unit and default"; fail=1; }
"$rc" animate --help | grep -q -- "--frames N .*(default: 48)" || { echo "FAIL: animate --help lacks the default"; fail=1; }
expect_status 0 "--quiet before the command" "$rc" --quiet modes "$src/vehicles/scooter150.yaml"
expect_status 0 "--verbose after the command" "$rc" modes "$src/vehicles/scooter150.yaml" --verbose --speed=25
grep -q "at 25 m/s" "$tmp/out" || { echo "FAIL: --speed=25"; fail=1; }
expect_status 2 "missing option value" "$rc" modes "$src/vehicles/scooter150.yaml" --speed
expect_status 2 "two vehicles" "$rc" modes "$src/vehicles/scooter150.yaml" "$src/vehicles/scooter150.yaml"
expect_status 2 "analyze bad --speeds" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$src/vehicles/missions/urban.yaml" --speeds 5,x -o "$tmp/bad-out"
expect_status 2 "analyze half --nyquist" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$src/vehicles/missions/urban.yaml" --nyquist 3 -o "$tmp/bad-out"
expect_status 2 "report bad --dpi" "$rc" report "$src/vehicles/scooter150.yaml" ${frames:+--frames $frames} --dpi 5000 -o "$tmp/bad-out"
expect_status 2 "animate bad --frames" "$rc" animate "$src/vehicles/scooter150.yaml" --frames 7 -o "$tmp/bad-out"
grep -q "error: --frames: expected a whole number from 8 to 480, found '7'" "$tmp/err" || { echo "FAIL: --frames message"; cat "$tmp/err"; fail=1; }
[ -e "$tmp/bad-out" ] && { echo "FAIL: output written for a bad option value"; fail=1; }

# JSON outputs parse and carry the documented keys
expect_status 0 "modes --json" "$rc" modes "$src/vehicles/scooter150.yaml" --speed 20 --json
python3 - "$tmp/out" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
assert d["speed_mps"] == 20 and d["vehicle"], d.keys()
# every JSON names the tool and its version, and the layout's schema_version (results_io.h)
assert d["tool"].startswith("ridecomfort ") and d["schema_version"] == 1, d
names = [m["name"] for m in d["modes"]]
for n in ("bounce", "pitch", "rear hop", "front hop"):
    assert n in names, names
for m in d["modes"]:
    assert set(("name", "frequency_hz", "damping_ratio", "eigenvalue")) <= set(m), m.keys()
PY
expect_status 0 "linearize" "$rc" linearize "$src/vehicles/scooter150.yaml"
python3 - "$tmp/out" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
n = len(d["coordinates"])
for k in ("M", "C", "K"):
    assert len(d[k]) == n and all(len(r) == n for r in d[k]), k
for k in ("C_road", "K_road"):
    assert len(d[k]) == n and all(len(r) == 2 for r in d[k]), k
outs = {o["name"]: o["row"] for o in d["outputs"]}
assert "saddle_x" in outs and "saddle_z" in outs and len(outs["saddle_z"]) == n
assert abs(d["speed_mps"] - 20) < 1e-12 and 1.2 < d["wheelbase_m"] < 1.4
assert set(d["trim"]) == set(d["coordinates"])
assert d["tool"].startswith("ridecomfort ") and d["schema_version"] == 1, d
PY
# analyze: bad mission input is status 2 and writes nothing
for f in "$src"/tests/data/bad-missions/*.yaml; do
    expect_status 2 "analyze $(basename "$f")" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$f" -o "$tmp/bad-out"
    [ -e "$tmp/bad-out" ] && { echo "FAIL: $(basename "$f"): output directory written on error"; fail=1; }
done
expect_status 2 "analyze without missions" "$rc" analyze "$src/vehicles/scooter150.yaml" -o "$tmp/bad-out"
expect_status 2 "analyze bad grid" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$src/vehicles/missions/uniform.yaml" --df 0.3 -o "$tmp/bad-out"
# plausibility and the work estimate (issue 9): refused at once, exit 2, nothing written
um="$src/vehicles/missions/uniform.yaml"
expect_status 2 "analyze --speed 1e-9" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$um" --speed 1e-9 -o "$tmp/bad-out"
expect_status 2 "analyze --fmax 1e4" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$um" --fmax 1e4 -o "$tmp/bad-out"
expect_status 2 "analyze --speeds 0.1" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$um" --speeds 0.1,20 -o "$tmp/bad-out"
# 200001 points x 4 missions: 2.1e8 quadrature terms, beyond RC_WORK_LIMIT = 5e7 (measured 34 s, 370 MB)
m4="--mission $src/vehicles/missions/uniform.yaml --mission $src/vehicles/missions/mean-speed.yaml --mission $src/vehicles/missions/main-road.yaml --mission $src/vehicles/missions/urban.yaml"
expect_status 2 "analyze --df 1e-4" "$rc" analyze "$src/vehicles/scooter150.yaml" $m4 --df 1e-4 -o "$tmp/bad-out"
grep -q "allow-large" "$tmp/err" || { echo "FAIL: --df 1e-4: the work-estimate error does not name --allow-large"; cat "$tmp/err"; fail=1; }
[ -e "$tmp/bad-out" ] && { echo "FAIL: refused analysis wrote $tmp/bad-out"; fail=1; }
expect_status 2 "modes --speed 0.2" "$rc" modes "$src/vehicles/scooter150.yaml" --speed 0.2
# analyze: every file present, CSV headers carry units, two runs byte-identical
m="$src/vehicles/missions"
for run in a b; do
    expect_status 0 "analyze run $run" "$rc" analyze "$src/vehicles/scooter150.yaml" --mission "$m/uniform.yaml" \
        --mission "$m/mean-speed.yaml" --mission "$m/main-road.yaml" --mission "$m/urban.yaml" -o "$tmp/an-$run"
done
for f in results.json frf.csv correlated_frf.csv road_psd.csv acceleration_psd.csv nyquist.csv indices.csv \
         modes.csv mission_urban.csv speed_density_main-road.csv; do
    [ -s "$tmp/an-a/$f" ] || { echo "FAIL: analyze did not write $f"; fail=1; }
done
head -n 1 "$tmp/an-a/frf.csv" | grep -q 'saddle_z_front_re \[(m/s^2)/m\]' || { echo "FAIL: frf.csv header units"; fail=1; }
diff -r "$tmp/an-a" "$tmp/an-b" >/dev/null || { echo "FAIL: two analyze runs differ"; fail=1; }
ls -A "$tmp/an-a" | grep -q '^\.' && { echo "FAIL: temporary files left in the output"; fail=1; }
python3 - "$tmp/an-a/results.json" "$("$rc" --version)" <<'PY' || { echo "FAIL: results.json tool/schema_version"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert d["tool"] == sys.argv[2] and d["schema_version"] == 1, (d["tool"], d.get("schema_version"))
PY

# report: the default template's sections, figures in four formats, reproducible
for run in a b; do
    expect_status 0 "report run $run" "$rc" report "$src/vehicles/scooter150.yaml" ${frames:+--frames $frames} -o "$tmp/rep-$run"
done
diff -r "$tmp/rep-a" "$tmp/rep-b" >/dev/null || { echo "FAIL: two report runs differ"; diff -rq "$tmp/rep-a" "$tmp/rep-b"; fail=1; }
pages=$(pdfinfo "$tmp/rep-a/report.pdf" | sed -n 's/^Pages: *//p')
[ "$pages" -ge 9 ] && [ "$pages" -le 14 ] || { echo "FAIL: report has $pages pages"; fail=1; }
pdfinfo "$tmp/rep-a/report.pdf" | grep -q 'A4' || { echo "FAIL: report is not A4"; fail=1; }
pdftotext -layout "$tmp/rep-a/report.pdf" "$tmp/rep.txt"
for t in "Ride comfort design review" "Contents" "Vehicle data and trim" "Modal analysis" \
         "Frequency response functions" "Wheelbase filtering" "Correlated FRFs" "Road and acceleration spectra" \
         "Mission averages" "Comfort indices" "Tyre load variation" "Sensitivity to the suspension settings" \
         "Method and conventions" "Table 3:" "Table 4:" "Figure 10:" "Bounce" "Front hop" "main-road" \
         "Page 1 of $pages" "extremely uncomfortable"; do
    grep -q "$t" "$tmp/rep.txt" || { echo "FAIL: report text lacks '$t'"; fail=1; }
done
n_fig=0
for f in "$tmp"/rep-a/figures/*.png; do
    b=${f%.png}
    for e in pdf svg csv; do [ -s "$b.$e" ] || { echo "FAIL: $(basename "$b").$e missing"; fail=1; }; done
    n_fig=$((n_fig + 1))
done
[ "$n_fig" -eq 10 ] || { echo "FAIL: $n_fig figures, expected 10"; fail=1; }
[ -s "$tmp/rep-a/results.json" ] || { echo "FAIL: report without results.json"; fail=1; }
# the summary template: two pages; Letter paper on request; a bad template is status 2
expect_status 0 "summary report" "$rc" report "$src/vehicles/scooter150.yaml" ${frames:+--frames $frames} --template "$src/templates/summary.yaml" -o "$tmp/sum"
[ "$(pdfinfo "$tmp/sum/report.pdf" | sed -n 's/^Pages: *//p')" -eq 2 ] || { echo "FAIL: summary is not 2 pages"; fail=1; }
sed 's/^paper: A4/paper: letter/' "$src/templates/summary.yaml" > "$tmp/letter.yaml"
sed -i "s#\.\./vehicles#$src/vehicles#" "$tmp/letter.yaml"
expect_status 0 "letter report" "$rc" report "$src/vehicles/scooter150.yaml" ${frames:+--frames $frames} --template "$tmp/letter.yaml" -o "$tmp/let"
pdfinfo "$tmp/let/report.pdf" | grep -q 'letter' || { echo "FAIL: letter paper"; fail=1; }
for f in "$src"/tests/data/bad-templates/*.yaml; do
    expect_status 2 "report $(basename "$f")" "$rc" report "$src/vehicles/scooter150.yaml" ${frames:+--frames $frames} --template "$f" -o "$tmp/bad-rep"
    grep -Eq "^$f:[0-9]+:[0-9]+: error: " "$tmp/err" || { echo "FAIL: $(basename "$f"): no file:line:col"; fail=1; }
    [ -e "$tmp/bad-rep" ] && { echo "FAIL: report output written for a bad template"; fail=1; }
done

# report: the mode animations beside it
for m in bounce pitch rear-hop front-hop; do
    [ -s "$tmp/rep-a/modes/$m.gif" ] && [ -s "$tmp/rep-a/modes/$m-keyframes.png" ] || { echo "FAIL: report lacks modes/$m"; fail=1; }
done
grep -q "Mode shapes" "$tmp/rep.txt" || { echo "FAIL: report lacks the mode shapes page"; fail=1; }
# report --frames N: N frames per loop (48 by default), as the GIF's provenance says
grep -a -q "; ${frames:-48} frames in [0-9.]* s per " "$tmp/rep-a/modes/bounce.gif" || { echo "FAIL: report's bounce.gif is not ${frames:-48} frames"; fail=1; }
expect_status 0 "report without animations" "$rc" report "$src/vehicles/scooter150.yaml" ${frames:+--frames $frames} --no-animations -o "$tmp/rep-na"
[ -e "$tmp/rep-na/modes" ] && { echo "FAIL: --no-animations wrote modes/"; fail=1; }

# animate: one GIF per oscillating mode and a bump ride; bad options are status 2
expect_status 0 "animate" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim" --frames ${frames:-24} --size 640x360
for m in bounce pitch rear-hop front-hop; do
    head -c 6 "$tmp/anim/modes/$m.gif" | grep -q GIF89a || { echo "FAIL: animate $m.gif"; fail=1; }
done
[ -s "$tmp/anim/forced/bump.gif" ] || { echo "FAIL: no bump animation"; fail=1; }
expect_status 0 "animate one mode, sine road" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim2" --mode pitch --frames 8
[ "$(ls "$tmp/anim2/modes" | grep -c '\.gif$')" -eq 1 ] || { echo "FAIL: --mode made other modes"; fail=1; }
expect_status 0 "animate webp" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim4" --mode bounce --frames 8 --format webp
head -c 12 "$tmp/anim4/modes/bounce.webp" | grep -q 'WEBP' && grep -q ANIM "$tmp/anim4/modes/bounce.webp" || { echo "FAIL: not an animated WebP"; fail=1; }
# provenance and time scale: the GIF comment extension and the WebP XMP packet
# name tool, vehicle, mode, frequency and magnification; the stated slow-down is
# the loop's playback over the mode's period: 8 frames of round(200/8) = 25 cs
# (rc_anim_defaults: 2 s per loop) = 2.0 s against 1/f, i.e. 2.0 f, printed with
# 2 significant digits (tolerance 0.05 in the second digit)
"$rc" modes "$src/vehicles/scooter150.yaml" --json > "$tmp/modes.json"
python3 - "$tmp/anim2/modes/pitch.gif" "$tmp/anim4/modes/bounce.webp" "$tmp/modes.json" "$("$rc" --version)" <<'PY' || { echo "FAIL: animation provenance or time scale"; fail=1; }
import json, re, struct, sys
gif, webp, modes, version = sys.argv[1:5]
f = {m["name"]: m["frequency_hz"] for m in json.load(open(modes))["modes"]}
d = open(gif, "rb").read()
i = d.find(b"\x21\xfe")            # comment extension: introducer, label, sub-blocks
assert i > 0, "no GIF comment extension"
text, j = b"", i + 2
while d[j]:
    text += d[j + 1:j + 1 + d[j]]
    j += 1 + d[j]
gif_text = text.decode()
w = open(webp, "rb").read()
assert w[:4] == b"RIFF" and w[8:12] == b"WEBP"
k, xmp = 12, None
while k < len(w):
    tag, n = w[k:k + 4], struct.unpack("<I", w[k + 4:k + 8])[0]
    if tag == b"XMP ":
        xmp = w[k + 8:k + 8 + n].decode()
    k += 8 + n + (n & 1)
assert xmp and "<xmp:CreatorTool>%s</xmp:CreatorTool>" % version in xmp, xmp
for text, mode in ((gif_text, "pitch"), (xmp, "bounce")):
    for key in (version, "vehicle: ", "mode: %s;" % mode, "frequency ", "magnification x"):
        assert key in text, (key, text)
    freq = float(re.search(r"frequency ([0-9.]+) Hz", text).group(1))
    assert abs(freq - f[mode]) < 5e-4 * f[mode], (freq, f[mode])  # %.4g
    slow = float(re.search(r"played ([0-9.]+)x slower than life", text).group(1))
    assert abs(slow - 2.0 * f[mode]) <= 0.051 * (10 if slow >= 10 else 1), (slow, 2.0 * f[mode])
PY
# --real-time: about 18 frames of 20 ms per 1/2.7 s bounce cycle, stated as real time
expect_status 0 "animate real time" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim5" --mode bounce --real-time
grep -a -q "played in real time" "$tmp/anim5/modes/bounce.gif" || { echo "FAIL: --real-time not stated"; fail=1; }
# an overdamped mode does not oscillate: refused, status 2, nothing written
expect_status 2 "animate overdamped mode" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim6" --mode surge
grep -q "error: --mode: 'surge' is overdamped" "$tmp/err" || { echo "FAIL: overdamped message"; cat "$tmp/err"; fail=1; }
[ -e "$tmp/anim6" ] && { echo "FAIL: animate wrote output for an overdamped mode"; fail=1; }
expect_status 2 "animate unknown mode" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim3" --mode wobble
expect_status 2 "animate bad size" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim3" --size 12x9
expect_status 2 "animate bad format" "$rc" animate "$src/vehicles/scooter150.yaml" -o "$tmp/anim3" --format avi
[ -e "$tmp/anim3" ] && { echo "FAIL: animate wrote output on bad input"; fail=1; }

# a vehicle with no trim: a numerical error (status 3), named, no output
expect_status 3 "no trim" "$rc" modes "$src/tests/data/no-trim.yaml"
grep -q "no trim" "$tmp/err" || { echo "FAIL: no-trim message"; cat "$tmp/err"; fail=1; }
[ -s "$tmp/out" ] && { echo "FAIL: output written on numerical error"; fail=1; }
exit $fail
