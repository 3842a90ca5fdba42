#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every shipped template against every subset of the shipped missions and a
single user-written mission: the report renders (status 0), every panel of
every figure has data (its CSV has data rows for that panel), no caption is
left with an empty placeholder, and a section that names a mission not in the
run is noted on stderr.
Usage: report_missions.py RIDECOMFORT SOURCE_DIR"""
import csv, glob, itertools, math, os, re, subprocess, sys, tempfile

exe, src = sys.argv[1], sys.argv[2]
# panels per figure kind, from the rc_figure_create calls in src/output/figures.c
PANELS = {"frf": 8, "nyquist": 2, "correlated_frf": 2, "road_psd": 1, "acceleration_psd": 2,
          "mission_psd": 2, "speed_density": 1, "mission_comparison": 2, "weighted_psd": 2,
          "sensitivity": 2,
          # templates/design-study.yaml: a line plot, a map (rc_sweep_plot_figure, sweep_io.c)
          "sweep": 1,
          # the time_domain section (templates/validation.yaml)
          "sim11-linear-vs-nonlinear-psd": 2, "sim-history-very-good": 3, "sim-history-average": 3,
          "sim-speed-histogram": 1}
# rows that only annotate a panel (markers, vectors, points, map grid) are not data
ANNOTATION = re.compile(r"^(marker|vector|point|grid) ")

def mission_name(path):
    m = re.search(r"^name:\s*(.+)$", open(path).read(), re.M)
    return m.group(1).strip() if m else os.path.splitext(os.path.basename(path))[0]

def template_missions(path):
    """Mission names the template's sections name."""
    names = set()
    for line in open(path):
        m = re.match(r"\s*missions:\s*\[(.*)\]", line)
        if m:
            names |= {x.strip() for x in m.group(1).split(",") if x.strip()}
    return names

def check_figures(figdir, what):
    bad = []
    for path in sorted(glob.glob(os.path.join(figdir, "*.csv"))):
        kind = re.sub(r"^fig\d+-", "", os.path.basename(path)[:-4])
        data = {}
        with open(path) as f:
            for row in csv.DictReader(f):
                if ANNOTATION.match(row["series"]):
                    continue
                try:
                    y = float(row["y"])
                except ValueError:
                    continue
                if math.isfinite(y):
                    data[int(row["panel"])] = data.get(int(row["panel"]), 0) + 1
        for p in range(PANELS[kind]):
            if data.get(p, 0) < 2:
                bad.append("%s: %s panel %d has no data" % (what, os.path.basename(path), p))
    return bad

shipped = sorted(glob.glob(os.path.join(src, "vehicles/missions/*.yaml")))
user = os.path.join(src, "tests/data/missions/commute.yaml")
subsets = [list(c) for n in range(1, len(shipped) + 1) for c in itertools.combinations(shipped, n)] + [[user]]
# RC_TEST_MISSION_SUBSETS=few (set by the valgrind setup, where one report takes
# minutes under memcheck): each shipped mission alone, all of them together and
# the user-written one, instead of every subset; the checks of each run are the same
few = os.environ.get("RC_TEST_MISSION_SUBSETS") == "few"
if few:
    subsets = [s for s in subsets if len(s) in (1, len(shipped))]
    print("RC_TEST_MISSION_SUBSETS=few: %d mission sets per template (single missions, all, user-written)" % len(subsets))
templates = sorted(glob.glob(os.path.join(src, "templates/*.yaml")))
vehicle = os.path.join(src, "vehicles/scooter150.yaml")
fail = []
runs = 0
with tempfile.TemporaryDirectory() as tmp:
    for tpl in templates:
        named = template_missions(tpl)
        # a time_domain section simulates two 60 s journeys (about 2.4 s CPU): the
        # validation template runs with the subset that has its mission, one that has
        # not, and the user-written mission only
        tpl_subsets = subsets
        if "time_domain" in open(tpl).read():
            tpl_subsets = [s for s in subsets if len(s) == 1 and not s[0].endswith("mean-speed.yaml")][:1] + \
                          [[m for m in shipped if m.endswith("mean-speed.yaml")], [user]]
        for missions in tpl_subsets:
            names = {mission_name(m) for m in missions}
            what = "%s with %s" % (os.path.basename(tpl), ", ".join(sorted(names)))
            out = os.path.join(tmp, "r%d" % runs)
            runs += 1
            cmd = [exe, "report", vehicle, "--template", tpl, "--no-animations", "--date", "2026-01-01", "-o", out]
            for m in missions:
                cmd += ["--mission", m]
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode != 0:
                fail.append("%s: status %d: %s" % (what, p.returncode, p.stderr.strip()))
                continue
            fail += check_figures(os.path.join(out, "figures"), what)
            text = subprocess.run(["pdftotext", os.path.join(out, "report.pdf"), "-"], capture_output=True,
                                  text=True).stdout
            if re.search(r"over the\s+mission,|the  +mission|missions\s+\(the|\{\w+\}", text):
                fail.append("%s: a caption with an empty placeholder" % what)
            missing = named - names
            noted = "not in this run" in p.stderr
            if bool(missing) != noted:
                fail.append("%s: missing %s but stderr %r" % (what, sorted(missing), p.stderr.strip()))
            subprocess.run(["rm", "-rf", out])
for f in fail:
    print("FAIL:", f)
print("%d reports, %d failures%s" % (runs, len(fail), " (fewer mission sets: RC_TEST_MISSION_SUBSETS=few)" if few else ""))
sys.exit(1 if fail else 0)
