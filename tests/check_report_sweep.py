#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A report template's sweep figure (`figure: sweep` with `set:`): the report
of templates/design-study.yaml has the figures with data, and their values
are the rows of `ridecomfort sweep` over the same parameters (one engine);
a bad `set:` item is an error at its file:line:col, status 2, nothing written.
Usage: check_report_sweep.py RIDECOMFORT SOURCE_DIR"""
import csv
import os
import subprocess
import sys
import tempfile

rc, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
vehicle = os.path.join(src, "vehicles", "scooter150.yaml")
tpl = os.path.join(src, "templates", "design-study.yaml")
ms = os.path.join(src, "vehicles", "missions")
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def run(args):
    return subprocess.run([rc] + args, capture_output=True, text=True)


def rows(path):
    return list(csv.DictReader(open(path)))


tmp = tempfile.mkdtemp()
out = os.path.join(tmp, "rep")
p = run(["report", vehicle, "--template", tpl, "--no-animations", "--date", "2026-01-01", "-o", out])
if p.returncode != 0:
    fail(f"report design-study: status {p.returncode}: {p.stderr}")
    sys.exit(1)
line_csv, map_csv = (os.path.join(out, "figures", f) for f in ("fig01-sweep.csv", "fig02-sweep.csv"))
for f in (line_csv, map_csv):
    for ext in ("pdf", "svg", "png"):
        if not os.path.getsize(f[:-3] + ext):
            fail(f"{f[:-3]}{ext} empty")

# the line figure: I0 of both missions at the 15 rear damping values, the reference marked
sw = os.path.join(tmp, "sweep1")
p = run(["sweep", vehicle, "--set", "suspension.rear.damping=700:2100:15", "--mission", os.path.join(ms, "main-road.yaml"),
         "--mission", os.path.join(ms, "urban.yaml"), "--jobs", "1", "-o", sw])
if p.returncode != 0:
    fail(f"sweep: status {p.returncode}: {p.stderr}")
    sys.exit(1)
ref = rows(os.path.join(sw, "sweep.csv"))
fig = rows(line_csv)
for mission in ("main-road", "urban"):
    pts = [(float(r["x"]), float(r["y"])) for r in fig if r["series"] == mission]
    want = [(float(r["suspension.rear.damping [N s/m]"]), float(r[f"{mission}_I0 [m/s^2/sqrt(m^3)]"])) for r in ref]
    if len(pts) != 15:
        fail(f"line figure: {len(pts)} points of {mission}, expected 15")
    for (x, y), (wx, wy) in zip(pts, want):
        # the same engine and design: equal to the sweep's 10 printed digits
        if x != wx or abs(y - wy) > 1e-9 * abs(wy):
            fail(f"line figure {mission}: ({x}, {y}) against sweep.csv ({wx}, {wy})")
if not any(r["series"].startswith("vline reference") or "reference" in r["series"] for r in fig):
    fail("line figure: the reference design is not marked")
if fig and fig[0]["x_name"] != "suspension.rear.damping [N s/m]":
    fail(f"line figure: x column {fig[0]['x_name']}")

# the map: 9 x 9 designs of the first mission (main-road), equal to the sweep's rows, reference marked
sw2 = os.path.join(tmp, "sweep2")
p = run(["sweep", vehicle, "--set", "suspension.front.damping=450:1050:9", "--set", "suspension.rear.damping=900:1800:9",
         "--mission", os.path.join(ms, "main-road.yaml"), "--jobs", "1", "-o", sw2])
ref2 = {(r["suspension.front.damping [N s/m]"], r["suspension.rear.damping [N s/m]"]): float(r["main-road_I0 [m/s^2/sqrt(m^3)]"])
        for r in rows(os.path.join(sw2, "sweep.csv"))}
# the map's CSV lists the grid nodes ("grid I0": x, y) and their values in the same order ("value I0")
grid = [r for r in rows(map_csv) if r["series"] == "grid I0"]
vals = [float(r["y"]) for r in rows(map_csv) if r["series"] == "value I0"]
if len(grid) != 81 or len(vals) != 81:
    fail(f"map figure: {len(grid)} grid nodes and {len(vals)} values, expected 81")
for r, got in zip(grid, vals):
    key = ("%.15g" % float(r["x"]), "%.15g" % float(r["y"]))
    want = ref2.get(key)
    if want is None or abs(got - want) > 1e-9 * abs(want):
        fail(f"map figure at {key}: {got} against sweep.csv {want}")
        break
points = [r for r in rows(map_csv) if r["series"].startswith("point reference")]
if [(float(r["x"]), float(r["y"])) for r in points] != [(750.0, 1350.0)]:
    fail(f"map figure: reference point {points}, expected the file's 750, 1350 N s/m")
text = subprocess.run(["pdftotext", os.path.join(out, "report.pdf"), "-"], capture_output=True, text=True).stdout
for t in ("Rear damping", "Front and rear damping", "against the rear"):
    if t not in text:
        fail(f"report text lacks '{t}'")

# bad set: items: each at its line and column of the template, status 2, nothing written
# (the last: 1200 x 9 = 10800 designs, over RC_TPL_MAX_SWEEP 10000)
base = open(tpl).read().replace("../vehicles", os.path.join(src, "vehicles"))
cases = [
    ("suspension.rear.damping=700:2100:15", "suspension.rear.dampng=700:2100:15",
     "suspension.rear.dampng: expected a known key (did you mean 'damping'?)"),
    ("suspension.rear.damping=700:2100:15", "suspension.rear.damping=700:2100",
     "sections[1].set[0]: expected a range LO:HI:N, found '700:2100'"),
    ("suspension.rear.damping=700:2100:15", "suspension.rear.damping=-700:2100:15",
     "expected a non-negative number (damping coefficient in N s/m), found -700"),
    ("suspension.rear.damping=700:2100:15", "name=1,2", "name: expected a numeric key of the vehicle schema"),
    ("suspension.front.damping=450:1050:9", "suspension.front.damping=450:1050:1200",
     "expected a sweep of at most 10000 designs in a report"),
]
for k, (old, new, msg) in enumerate(cases):
    bad = os.path.join(tmp, f"bad{k}.yaml")
    text = base.replace(old, new, 1)
    open(bad, "w").write(text)
    lines = text.splitlines()
    ln = next(i for i, l in enumerate(lines) if new in l) + 1
    col = lines[ln - 1].index("- " + new) + 3 if "- " + new in lines[ln - 1] else None
    o = os.path.join(tmp, f"bad-out{k}")
    p = run(["report", vehicle, "--template", bad, "--no-animations", "-o", o])
    where = f"{bad}:{ln}:{col}: error: " if "at most" not in msg else f"{bad}:"
    if p.returncode != 2 or msg not in p.stderr or where not in p.stderr:
        fail(f"bad set {new}: status {p.returncode}, expected 2 with '{where}...{msg}': {p.stderr.strip()}")
    if os.path.exists(o):
        fail(f"bad set {new}: output written")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
