#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`ridecomfort compare` against two independent `analyze` runs, thresholds
that must hold and must fail (exit status, junit.xml read with
xml.etree), bad thresholds files with their exact messages, reproducibility.
Usage: check_compare.py RIDECOMFORT SOURCE_DIR"""
import csv
import filecmp
import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

rc, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
base = os.path.join(src, "vehicles", "scooter150.yaml")
variant = os.path.join(src, "vehicles", "scooter150-soft-front.yaml")
missions = [os.path.join(src, "vehicles", "missions", m + ".yaml") for m in ("urban", "main-road")]
mission_args = [a for m in missions for a in ("--mission", m)]
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def run(args, cwd=None):
    return subprocess.run([rc] + args, capture_output=True, text=True, cwd=cwd)


def near(got, want, rtol, atol, what):
    if got is None or abs(got - want) > atol + rtol * abs(want):
        fail(f"{what}: {got} against {want} (rtol {rtol}, atol {atol})")


tmp = tempfile.mkdtemp()

# ---- the reference: two analyze runs ----
ref = {}
for name, path in (("base", base), ("variant", variant)):
    out = os.path.join(tmp, "analyze-" + name)
    p = run(["analyze", path] + mission_args + ["-o", out])
    if p.returncode != 0:
        fail(f"analyze {name}: status {p.returncode}: {p.stderr}")
        sys.exit(1)
    ref[name] = json.load(open(os.path.join(out, "results.json")))

# ---- compare without thresholds: the deltas are the differences of the analyze runs ----
out = os.path.join(tmp, "cmp")
p = run(["compare", base, variant] + mission_args + ["--date", "2026-01-01", "-o", out])
if p.returncode != 0:
    fail(f"compare: status {p.returncode}, expected 0: {p.stderr}")
    sys.exit(1)
cmp = json.load(open(os.path.join(out, "comparison.json")))
if cmp["schema_version"] != 1 or cmp["base"]["file"] != base or len(cmp["variants"]) != 1:
    fail("comparison.json: schema_version, base or variants")
v = cmp["variants"][0]
if v["differences"] != [{"path": "suspension.front.stiffness", "base": "17650", "variant": "14000"}]:
    fail(f"differences: {v['differences']} (the variant file changes only the fork stiffness)")

# the merged trees: a number written differently is the same value, a null removes a key, `name` is left out
vdir = os.path.join(tmp, "variants")
os.makedirs(vdir)
spelled = os.path.join(vdir, "spelled.yaml")
open(spelled, "w").write("extends: %s\nname: other name\nsuspension:\n  front: {damping: 7.5e2}\n  rear: {damping: 1400}\n"
                         "aerodynamics: {lift_area: null}\n" % base)
p = run(["compare", base, spelled, "--mission", missions[0], "-o", os.path.join(tmp, "spelled")])
if p.returncode != 0:
    fail(f"compare spelled: status {p.returncode}: {p.stderr}")
else:
    d = json.load(open(os.path.join(tmp, "spelled", "comparison.json")))["variants"][0]["differences"]
    want = [{"path": "suspension.rear.damping", "base": "1350", "variant": "1400"},
            {"path": "aerodynamics.lift_area", "base": "0.05", "variant": None}]
    if sorted(d, key=lambda x: x["path"]) != sorted(want, key=lambda x: x["path"]):
        fail(f"differences of the merged trees: {d}, expected {want}")

# results.json keys of each mission result name in comparison.json
keys = {"I": "I", "I0": "I0", "Q": "Q", "Q0": "Q0", "weighted_rms_x": "weighted_rms_x_mps2",
        "weighted_rms_z": "weighted_rms_z_mps2"}
for k, m in enumerate(v["missions"]):
    rb, rv = ref["base"]["missions"][k], ref["variant"]["missions"][k]
    if m["name"] != rb["name"]:
        fail(f"mission {k}: {m['name']} against {rb['name']}")
    pairs = [(n, rb[key], rv[key]) for n, key in keys.items()]
    pairs += [("adhesion_index." + w, rb["adhesion_index"][w], rv["adhesion_index"][w]) for w in ("front", "rear")]
    pairs += [("point_weighted_rms." + o, rb["point_weighted_rms_mps2"][o], rv["point_weighted_rms_mps2"][o])
              for o in rb["point_weighted_rms_mps2"]]
    for name, b, x in pairs:
        r = m["results"].get(name)
        if r is None:
            fail(f"{m['name']}: no {name} in comparison.json")
            continue
        # both files print 15 significant digits of the same computation
        near(r["base"], b, 1e-13, 0, f"{m['name']} {name} base")
        near(r["variant"], x, 1e-13, 0, f"{m['name']} {name} variant")
        near(r["delta"], x - b, 1e-12, 1e-13 * abs(b), f"{m['name']} {name} delta")
        near(r["delta_percent"], 100 * (x - b) / abs(b), 1e-9, 1e-9, f"{m['name']} {name} delta_percent")
for name in ("bounce", "pitch"):
    mb = next(mo for mo in ref["base"]["modes"] if mo["name"] == name)
    mv = next(mo for mo in ref["variant"]["modes"] if mo["name"] == name)
    r = v["vehicle_results"][f"modes.{name}.frequency_hz"]
    near(r["delta"], mv["frequency_hz"] - mb["frequency_hz"], 1e-12, 1e-12, f"{name} frequency delta")
    r = v["vehicle_results"][f"modes.{name}.damping_ratio"]
    near(r["delta"], mv["damping_ratio"] - mb["damping_ratio"], 1e-12, 1e-12, f"{name} damping delta")

# comparison.csv: one row per variant and mission, the same numbers (10 digits)
rows = list(csv.DictReader(open(os.path.join(out, "comparison.csv"))))
if len(rows) != 2:
    fail(f"comparison.csv: {len(rows)} rows, expected 1 variant x 2 missions")
for k, row in enumerate(rows):
    near(float(row["I0 delta [%]"]), v["missions"][k]["results"]["I0"]["delta_percent"], 1e-9, 1e-12, "csv I0 delta %")
md = open(os.path.join(out, "summary.md")).read()
if md.count("| `" + variant + "` |") != 2:
    fail("summary.md: expected one table row per mission")

# two runs: byte-identical files
out2 = os.path.join(tmp, "cmp2")
run(["compare", base, variant] + mission_args + ["--date", "2026-01-01", "-o", out2])
for f in ("comparison.pdf", "comparison.json", "comparison.csv", "summary.md", "junit.xml"):
    if not filecmp.cmp(os.path.join(out, f), os.path.join(out2, f), shallow=False):
        fail(f"{f}: two runs differ")

# ---- a threshold that must fail, one that must hold ----
th = os.path.join(tmp, "th.yaml")
# the soft fork changes I0 by under 1 % (above), so demanding a 50 % improvement fails on both
# missions; the variant's bounce damping (36 %, README Table 1 method) holds a 25 % minimum
open(th, "w").write("I0: {max_increase_percent: -50}\nmodes.bounce.damping_ratio: {min: 0.25}\n")
out3 = os.path.join(tmp, "cmp3")
p = run(["compare", base, variant] + mission_args + ["--thresholds", th, "-o", out3])
if p.returncode != 4:
    fail(f"failing threshold: status {p.returncode}, expected 4: {p.stderr}")
root = ET.parse(os.path.join(out3, "junit.xml")).getroot()
cases = root.findall("./testsuite/testcase")
fails = root.findall("./testsuite/testcase/failure")
if root.tag != "testsuites" or int(root.get("tests")) != len(cases) or int(root.get("failures")) != len(fails):
    fail(f"junit.xml: totals {root.attrib} against {len(cases)} cases, {len(fails)} failures")
# one test case per variant x threshold: the I0 limit applies to both missions and fails on both
# (one case, one failure listing the two missions), the bounce damping limit holds
if len(cases) != 2 or len(fails) != 1:
    fail(f"junit.xml: {len(cases)} test cases and {len(fails)} failures, expected 2 (I0, bounce) and 1 (I0)")
if [c.get("name") for c in cases] != ["I0 max_increase_percent -50", "modes.bounce.damping_ratio min 0.25"]:
    fail(f"junit test case names: {[c.get('name') for c in cases]}")
for f in fails:
    msg = f.get("message")
    mnames = [rb["name"] for rb in ref["base"]["missions"]]
    if not msg.startswith("I0 max_increase_percent -50 fails on 2 of 2 missions:") or \
            any(m + " measured " not in msg for m in mnames):
        fail(f"junit failure message: {msg}")
    lines = f.text.strip().split("\n")
    if len(lines) != 2:
        fail(f"junit failure text: {len(lines)} lines, expected one per failing mission: {f.text}")
    for k, line in enumerate(lines):
        rb, rv = ref["base"]["missions"][k], ref["variant"]["missions"][k]
        if not line.startswith(rb["name"] + ": measured ") or "limit max_increase_percent -50" not in line:
            fail(f"junit failure line: {line}")
            continue
        want = 100 * (rv["I0"] - rb["I0"]) / rb["I0"]
        got = float(line.split("measured ")[1].split(",")[0])
        # %.10g of the % change against the change of two analyze runs' I0 (15 digits each)
        near(got, want, 1e-8, 1e-10, "junit measured I0 change")
checks = json.load(open(os.path.join(out3, "comparison.json")))["variants"][0]["checks"]
if [c["pass"] for c in checks] != [False, False, True]:
    fail(f"checks: {checks}")
p = run(["compare", base, variant] + mission_args + ["--thresholds", os.path.join(src, "vehicles", "thresholds.yaml"),
         "-o", os.path.join(tmp, "cmp4")])
if p.returncode != 0:
    fail(f"vehicles/thresholds.yaml on the shipped variant: status {p.returncode}, expected 0: {p.stderr}")
root = ET.parse(os.path.join(tmp, "cmp4", "junit.xml")).getroot()
# one case per threshold of the file that applies: its 10 limits (I0, Q0, two adhesion, two damping
# ratios, bounce frequency min and max, front sag, and urban's own I0, which replaces the general
# I0 limit on urban only, so both apply)
thr_entries = 10
if root.get("failures") != "0" or int(root.get("tests")) != thr_entries or \
        len(root.findall("./testsuite/testcase")) != thr_entries:
    fail(f"holding thresholds: junit {root.attrib}, expected {thr_entries} cases, no failure")

# ---- the work estimate covers every design's analysis ----
# four missions, each a 50-bin histogram with 256 quadrature panels per piece: 16384 speed nodes
# (RC_MAX_SPEED_NODES) x 400 frequency points = 6.55e6 terms each (analysis.h), 2.6e7 for one
# analysis, within RC_WORK_LIMIT 5e7; base + variant are two analyses, 5.2e7, beyond it
heavy = []
for i in range(4):
    h = os.path.join(tmp, f"heavy{i}.yaml")
    edges = ", ".join("%g" % (5 + 0.6 * j) for j in range(51))
    open(h, "w").write(f"name: heavy{i}\nspeed: {{distribution: histogram, edges: [{edges}], weights: [{', '.join(['1'] * 50)}]}}\n"
                       "road: {class: average}\nquadrature_panels: 256\n")
    heavy += ["--mission", h]
o = os.path.join(tmp, "cmp-large")
p = run(["compare", base, variant] + heavy + ["-o", o])
if p.returncode != 2 or "--allow-large" not in p.stderr or "2 analyses" not in p.stderr:
    fail(f"compare over the work limit: status {p.returncode}, expected 2 naming --allow-large: {p.stderr.strip()}")
if os.path.exists(o):
    fail("compare over the work limit: output written")
p = run(["-v", "compare", base, variant] + heavy[:2] + ["-o", o, "--help"])
if p.returncode != 0 or "--allow-large" not in p.stdout:
    fail(f"compare --help does not list --allow-large: {p.stdout}")

# ---- bad thresholds files: status 2, the exact messages, nothing written ----
bad = os.path.join(src, "tests", "data", "bad-thresholds")
for name in sorted(os.listdir(bad)):
    if not name.endswith(".yaml"):
        continue
    o = os.path.join(tmp, "bad-" + name)
    p = run(["compare", base, variant, "--mission", missions[0], "--thresholds", name, "-o", o], cwd=bad)
    got = [line for line in p.stderr.splitlines() if ": error: " in line]
    want = open(os.path.join(bad, name[:-5] + ".expected")).read().splitlines()
    if p.returncode != 2:
        fail(f"{name}: status {p.returncode}, expected 2")
    if got != want:
        fail(f"{name}: messages\n  {got}\nexpected\n  {want}")
    if os.path.exists(o):
        fail(f"{name}: {o} written on invalid input")

# bad command lines
for args, what in (([base, "-o", os.path.join(tmp, "x")], "one design"),
                   ([base, variant], "no -o"),
                   ([base, variant, "--thresholds", os.path.join(tmp, "none.yaml"), "-o", os.path.join(tmp, "y")],
                    "missing thresholds file")):
    p = run(["compare"] + args)
    if p.returncode != 2:
        fail(f"compare {what}: status {p.returncode}, expected 2")

# ---- the README's CI recipe: both snippets are YAML, the script they run works ----
try:
    import yaml
    readme = open(os.path.join(src, "README.md")).read()
    recipe = readme[readme.index("#### CI recipe"):]
    blocks = [b.split("```", 1)[0] for b in recipe.split("```yaml\n")[1:3]]
    gh, gl = (yaml.safe_load(b) for b in blocks)
    steps = gh["jobs"]["compare"]["steps"]
    if not any("doc/ci/compare-variants.sh" in st.get("run", "") for st in steps):
        fail("GitHub Actions snippet does not run doc/ci/compare-variants.sh")
    if "doc/ci/compare-variants.sh" not in " ".join(gl["comfort"]["script"]) or \
            gl["comfort"]["artifacts"]["reports"]["junit"] != "comparison/*/junit.xml":
        fail("GitLab CI snippet: script or junit report")
except ImportError:
    print("note: python3-yaml missing, README snippets not parsed")
script = os.path.join(src, "doc", "ci", "compare-variants.sh")
vehicles = os.path.join(src, "vehicles")
for thresholds, want in ((os.path.join(vehicles, "thresholds.yaml"), 0), (th, 4)):
    o = os.path.join(tmp, "ci-%d" % want)
    summary = os.path.join(tmp, "summary-%d.md" % want)
    p = subprocess.run(["sh", script, rc, vehicles, thresholds, o], capture_output=True, text=True,
                       env=dict(os.environ, SUMMARY=summary))
    if p.returncode != want:
        fail(f"compare-variants.sh with {thresholds}: status {p.returncode}, expected {want}: {p.stderr}")
    variants = [f[:-5] for f in os.listdir(vehicles) if f.endswith(".yaml") and
                any(line.startswith("extends:") for line in open(os.path.join(vehicles, f)))]
    for name in variants:
        if not os.path.exists(os.path.join(o, name, "junit.xml")):
            fail(f"compare-variants.sh: no {name}/junit.xml")
    if open(summary).read().count("## ridecomfort compare") != len(variants):
        fail("compare-variants.sh: one summary per variant expected in $SUMMARY")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
