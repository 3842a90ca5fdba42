#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`ridecomfort optimize`: the optimum written as a variant file reproduces the
optimum (an independent `analyze` of it), holds the constraints, changes only
the varied keys, extends the input; the search path stays in the bounds; the
compare sheet is there; bad options are status 2 with nothing written.
Usage: check_optimize.py RIDECOMFORT SOURCE_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

import yaml

rc, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
vehicle = os.path.join(src, "vehicles", "scooter150.yaml")
urban = os.path.join(src, "vehicles", "missions", "urban.yaml")
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def run(args):
    return subprocess.run([rc] + args, capture_output=True, text=True)


tmp = tempfile.mkdtemp()
out = os.path.join(tmp, "opt")
SAG = 0.035
p = run(["optimize", vehicle, "--vary", "suspension.rear.damping=300:1500", "--vary",
         "suspension.rear.stiffness=8000:20000", "--minimize", "I0@urban", "--constraint",
         f"static_sag.rear <= {SAG}", "--mission", urban, "--tolerance", "1e-4", "--date", "2026-01-01", "-o", out])
if p.returncode != 0:
    fail(f"optimize: status {p.returncode}: {p.stderr}")
    sys.exit(1)

# a second run into the same folder writes the same bytes (the files name the folder)
out2 = os.path.join(tmp, "opt-first")
shutil.copytree(out, out2)
run(["optimize", vehicle, "--vary", "suspension.rear.damping=300:1500", "--vary",
     "suspension.rear.stiffness=8000:20000", "--minimize", "I0@urban", "--constraint",
     f"static_sag.rear <= {SAG}", "--mission", urban, "--tolerance", "1e-4", "--date", "2026-01-01", "-o", out])
for f in ("optimum.yaml", "optimum.json", "path.csv", "convergence.csv", "convergence.pdf",
          os.path.join("compare", "comparison.json"), os.path.join("compare", "comparison.pdf")):
    a, b = os.path.join(out, f), os.path.join(out2, f)
    if not os.path.exists(b) or open(a, "rb").read() != open(b, "rb").read():
        fail(f"{f}: two runs differ")

opt = yaml.safe_load(open(os.path.join(out, "optimum.yaml")))
if set(opt) != {"extends", "name", "suspension"} or set(opt["suspension"]) != {"rear"} or \
        set(opt["suspension"]["rear"]) != {"damping", "stiffness"}:
    fail(f"optimum.yaml: expected only extends, name and the two varied keys, found {opt}")
if not os.path.samefile(os.path.join(out, opt["extends"]), vehicle):
    fail(f"optimum.yaml extends {opt['extends']}, not the input")
res = json.load(open(os.path.join(out, "optimum.json")))
best = res["optimum"]
if best["status"] != "ok" or best["violation"] != 0 or best["constraints"][0] > SAG:
    fail(f"optimum.json: the optimum breaks the constraint: {best}")
if abs(best["parameters"]["suspension.rear.damping"] - opt["suspension"]["rear"]["damping"]) > 1e-9:
    fail("optimum.yaml and optimum.json disagree on the damping")
if not best["objective"] < res["start"]["objective"]:
    fail(f"optimum I0 {best['objective']} not below the start's {res['start']['objective']}")

# an independent analysis of the written variant reproduces the optimum's I0
p = run(["analyze", os.path.join(out, "optimum.yaml"), "--mission", urban, "-o", os.path.join(tmp, "an")])
if p.returncode != 0:
    fail(f"analyze optimum.yaml: status {p.returncode}: {p.stderr}")
else:
    i0 = json.load(open(os.path.join(tmp, "an", "results.json")))["missions"][0]["I0"]
    # the same design (17 digits in the file) through the same computation: 15 printed digits agree
    if abs(i0 - best["objective"]) > 1e-12 * abs(i0):
        fail(f"analyze of optimum.yaml: I0 {i0} against optimize's {best['objective']}")

# the compare sheet of the optimum against the input
cmp = json.load(open(os.path.join(out, "compare", "comparison.json")))
v = cmp["variants"][0]
if sorted(d["path"] for d in v["differences"]) != ["suspension.rear.damping", "suspension.rear.stiffness"]:
    fail(f"compare/comparison.json differences: {v['differences']}")
if v["vehicle_results"]["static_sag.rear"]["variant"] > SAG:
    fail(f"compare: the optimum's rear sag {v['vehicle_results']['static_sag.rear']['variant']} above {SAG}")
if not os.path.exists(os.path.join(out, "compare", "comparison.pdf")):
    fail("compare/comparison.pdf missing")

# the search path: one row per design, all within the bounds
rows = list(csv.DictReader(open(os.path.join(out, "path.csv"))))
if len(rows) != res["evaluations"]:
    fail(f"path.csv: {len(rows)} rows for {res['evaluations']} designs")
for r in rows:
    d, k = float(r["suspension.rear.damping"]), float(r["suspension.rear.stiffness"])
    if not (300 <= d <= 1500 and 8000 <= k <= 20000):
        fail(f"path.csv: design outside the bounds: {d}, {k}")
        break
for f in ("convergence.pdf", "convergence.svg", "convergence.png", "convergence.csv"):
    if not os.path.exists(os.path.join(out, f)):
        fail(f"{f} missing")

# the command against a fine `ridecomfort sweep` of the same box (41 x 41, urban), as the issue
# checks it: the optimum feasible, no worse than the sweep's best feasible design (1e-9
# relative: the same evaluation) and within one grid spacing of it in each parameter. Two
# active limits of different kinds (tests/test_optimize.c and the README's study have them
# with their numbers): a bounce frequency at least 2.5 Hz (two local optima along the limit,
# the better at 93.5 kg on the 8 kN/m bound, far from the file's 75 kg, 16 kN/m) and a front
# adhesion index at most 0.435 (a small feasible island, its best point on the 30 kN/m bound).
def sweep_best(d, a, b, objective, con, op, bound):
    best = None
    for r in csv.DictReader(open(os.path.join(d, "sweep.csv"))):
        if r["status"] != "ok":
            continue
        val = {k.split(" [")[0]: v for k, v in r.items()}
        c = float(val[con])
        if (c <= bound) if op == "<=" else (c >= bound):
            o = float(val[objective])
            if best is None or o < best[0]:
                best = (o, float(val[a]), float(val[b]))
    return best


fine = [("bodies.rider.mass", 50, 110, "suspension.rear.stiffness", 8000, 24000, "modes.bounce.frequency_hz",
         "bounce_frequency", ">=", 2.5),
        ("suspension.front.damping", 100, 1500, "suspension.front.stiffness", 8000, 30000, "adhesion_index.front",
         "urban_adhesion_front", "<=", 0.435)]
for k, (a, alo, ahi, b, blo, bhi, con, column, op, bound) in enumerate(fine):
    sd, od = os.path.join(tmp, f"fine-sweep{k}"), os.path.join(tmp, f"fine-opt{k}")
    p = run(["sweep", vehicle, "--set", f"{a}={alo}:{ahi}:41", "--set", f"{b}={blo}:{bhi}:41", "--mission", urban,
             "-o", sd])
    q = run(["optimize", vehicle, "--vary", f"{a}={alo}:{ahi}", "--vary", f"{b}={blo}:{bhi}", "--minimize", "I0@urban",
             "--constraint", f"{con} {op} {bound}", "--mission", urban, "--date", "2026-01-01", "-o", od])
    if p.returncode or q.returncode:
        fail(f"fine sweep {con}: sweep status {p.returncode}, optimize {q.returncode}: {p.stderr} {q.stderr}")
        continue
    best = sweep_best(sd, a, b, "urban_I0", column, op, bound)
    opt = json.load(open(os.path.join(od, "optimum.json")))["optimum"]
    x, v = [opt["parameters"][a], opt["parameters"][b]], opt["constraints"][0]
    h = [(ahi - alo) / 40, (bhi - blo) / 40]
    if opt["violation"] != 0 or not ((v <= bound) if op == "<=" else (v >= bound)):
        fail(f"fine sweep {con}: the optimum breaks the constraint: {v}")
    if opt["objective"] > best[0] * (1 + 1e-9) or abs(x[0] - best[1]) > h[0] or abs(x[1] - best[2]) > h[1]:
        fail(f"fine sweep {con}: optimum {x}, I0 {opt['objective']}, against the sweep's best {best[1:]}, I0 {best[0]} "
             f"(spacing {h})")

# bad options: status 2, a message, nothing written
base = [vehicle, "--mission", urban, "-o"]
cases = [
    (["--vary", "suspension.rear.dampng=300:1500", "--minimize", "I0"], "did you mean 'damping'"),
    (["--vary", "suspension.rear.damping=1500:300", "--minimize", "I0"], "expected finite bounds LO < HI"),
    (["--vary", "suspension.rear.damping=0x10:1500", "--minimize", "I0"], "expected finite bounds LO < HI, found '0x10:1500'"),
    (["--vary", "suspension.rear.damping", "--minimize", "I0"], "expected PATH=LO:HI"),
    (["--vary", "suspension.rear.damping=-5:300", "--minimize", "I0"], "non-negative"),
    (["--vary", "suspension.rear.damping=300:1500", "--minimize", "I9"], "expected a result"),
    (["--vary", "suspension.rear.damping=300:1500", "--minimize", "I0@motorway"], "expected a mission of this run"),
    (["--vary", "suspension.rear.damping=300:1500", "--minimize", "I0", "--constraint", "I0 < 3"], "expected 'RESULT"),
    # not a result of the design engine: every design a full analysis; 50 iterations and no scan
    # keep the estimate (1 + 2 x 51 + 50 x 3 designs and the compare sheet's 2: 255 analyses of
    # one mission, 3.2e7 terms) within the work limit, so the start design tells
    (["--vary", "suspension.rear.damping=300:1500", "--minimize", "modes.wobble.frequency_hz",
      "--max-iterations", "50", "--starts", "0"], "lacks"),
]
for k, (args, msg) in enumerate(cases):
    o = os.path.join(tmp, f"bad{k}")
    p = run(["optimize"] + base + [o] + args)
    if p.returncode != 2 or msg not in p.stderr:
        fail(f"optimize {' '.join(args)}: status {p.returncode}, expected 2 with '{msg}': {p.stderr.strip()}")
    if os.path.exists(o):
        fail(f"optimize {' '.join(args)}: {o} written on invalid input")

# the work estimate before any design: the start and up to min(--max-evaluations, scan + (1 +
# --starts) x ((N + 1) x (iterations + 1) + iterations x (N + 2))) designs of the engine for one
# parameter (each 401 frequency points x (1 + 1 mission) terms, analysis.h): --max-iterations
# 100000 with --starts 0 (no scan) is 1 + 500002 designs, 4e8 terms, beyond RC_WORK_LIMIT 5e7:
# status 2, nothing written; with the default 3 starts, 17 + 4 x 500002 designs, above
# --max-evaluations 1000000: 1 + 1000000
o = os.path.join(tmp, "large")
large = ["--vary", "suspension.rear.damping=300:1500", "--minimize", "I0@urban", "--max-iterations", "100000",
         "--max-evaluations", "1000000"]
for extra, designs in ((["--starts", "0"], "500003 designs"), ([], "1000001 designs")):
    p = run(["optimize"] + base + [o] + large + extra)
    if p.returncode != 2 or "--allow-large" not in p.stderr or designs not in p.stderr:
        fail(f"optimize over the work limit {extra}: status {p.returncode}, expected 2 naming --allow-large and "
             f"{designs}: {p.stderr.strip()}")
    if os.path.exists(o):
        fail("optimize over the work limit: output written")
# --allow-large lifts it (the search converges long before the iteration limit)
p = run(["optimize"] + base + [o] + large + ["--allow-large", "--tolerance", "1e-3"])
if p.returncode != 0 or not os.path.exists(os.path.join(o, "optimum.yaml")):
    fail(f"optimize --allow-large: status {p.returncode}: {p.stderr.strip()}")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
