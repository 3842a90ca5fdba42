#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Measured FRFs end to end. A synthetic rig test of a perturbed scooter
# (tests/data/rig/scooter150-perturbed.yaml, read only by tests/rig_synth and
# by the comparisons below) is written as UFF 58 in each form the reader
# accepts; `analyze --frf` on it must give the indices of `analyze` on the
# perturbed vehicle itself, and malformed inputs must be refused with exit 2
# and nothing written.
# Usage: check_rig.py RIDECOMFORT RIG_SYNTH SOURCE_DIR RIG_DUMP
from uff_text import datasets
import csv, json, os, shutil, subprocess, sys, tempfile

rc, synth, src, dump = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
truth = os.path.join(src, "tests/data/rig/scooter150-perturbed.yaml")
names = ["uniform", "mean-speed", "main-road", "urban"]
missions = []
for n in names:
    missions += ["--mission", os.path.join(src, "vehicles/missions", n + ".yaml")]
tmp = tempfile.mkdtemp()
failures = 0

def fail(msg):
    global failures
    failures += 1
    print("FAIL " + msg)

def close(got, want, what, rtol):
    if not abs(got - want) <= rtol * abs(want):
        fail(f"{what}: got {got:.7g}, want {want:.7g} (rtol {rtol})")

def run(args, code=0):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != code:
        fail(f"{' '.join(args)}: exit {p.returncode}, expected {code}\n{p.stderr}")
    return p

def indices(d):
    with open(os.path.join(d, "indices.csv")) as f:
        return {row["mission"]: row for row in csv.DictReader(f)}

def synth_test(name, *opts):
    base = os.path.join(tmp, name)
    run([synth, truth, base, *opts])
    return base + ".yaml"

# The model of the perturbed vehicle: the reference all measured runs are held to.
run([rc, "analyze", truth, *missions, "-o", os.path.join(tmp, "model")])
model = indices(os.path.join(tmp, "model"))

# Tolerances. The synthetic FRFs are the model's at 20 m/s sampled every 0.1 Hz
# from 0.1 Hz; analyze interpolates them onto its 0.05 Hz grid (geometric
# interpolation) and uses H(0.1 Hz) (f/0.1)^2 below. Measured on the exact
# (noise-free) test: I0 and Q0 within 0.02 % of the model for the missions
# whose mean speed is the test's 20 m/s (uniform, mean-speed): that is the
# interpolation error, and the check allows 0.1 %. The noise of 40 averages
# (1.6 % per point at gamma^2 = 0.98) moves the indices by a random amount,
# measured 0.02 % (seed 1) to 0.22 % (seed 7, Q0): about the 1.6 % point
# error over the ~50 independent points of a resonance peak; 0.5 % allowed. The
# main-road and urban missions (mean speeds 26 and 14 m/s) are analysed by
# the model at their own speed but measured once at 20 m/s: they differ by
# the speed dependence of the FRF, 0.1-0.2 % here (the paper: under 1 %):
# 1 % allowed.
cases = [
    ("exact", ["--exact"], 1e-3),
    ("noisy", [], 5e-3),
    ("magphase-uneven", ["--magphase", "--uneven", "--seed", "7"], 5e-3),
    ("no-coherence", ["--no-coherence", "--seed", "3"], 5e-3),
]
for name, opts, rtol in cases:
    test = synth_test(name, *opts)
    out = os.path.join(tmp, "frf-" + name)
    p = run([rc, "analyze", "--frf", test, *missions, "-o", out])
    if p.returncode:
        continue
    got = indices(out)
    for m in names:
        tol = rtol if m in ("uniform", "mean-speed") else 1e-2
        for key in ("I0 [m/s^2/sqrt(m^3)]", "Q0"):
            close(float(got[m][key]), float(model[m][key]), f"{name} {m} {key}", tol)
        for key in ("adhesion_front", "adhesion_rear"):
            close(float(got[m][key]), float(model[m][key]), f"{name} {m} {key}", 1e-2 if m in ("uniform", "mean-speed") else 0.15)
    res = json.load(open(os.path.join(out, "results.json")))
    if res["frf_source"] != "measured" or res["modes"] != []:
        fail(f"{name}: results.json does not say measured / has modes")
    low = res["measured"]["low_coherence_hz"]
    # gamma^2 = 0.98 - 0.5 exp(-f/0.6) < 0.8 below 0.6 ln(0.5/0.18) = 0.613 Hz: 0..0.6 Hz on the grid
    # (below the first measured frequency the coherence is the first one's)
    want_low = [] if name == "no-coherence" else [round(0.05 * i, 10) for i in range(0, 13)]
    if [round(x, 10) for x in low] != want_low:
        fail(f"{name}: low-coherence frequencies {low}, expected {want_low}")
    # the CSV written by analyze is itself a valid measurement file
    if name == "exact":
        desc = os.path.join(tmp, "roundtrip.yaml")
        with open(desc, "w") as f:
            f.write(f"data: {os.path.join(out, 'frf.csv')}\nwheelbase: {res['wheelbase_m']}\nspeed: 20\n"
                    "static_tyre_load: [%r, %r]\n" % tuple(res["missions"][0]["static_tyre_load_N"]))
        out2 = os.path.join(tmp, "roundtrip")
        if not run([rc, "analyze", "--frf", desc, *missions, "-o", out2]).returncode:
            again = indices(out2)
            for m in names:
                close(float(again[m]["I0 [m/s^2/sqrt(m^3)]"]), float(got[m]["I0 [m/s^2/sqrt(m^3)]"]), f"roundtrip {m} I0", 1e-6)

# Low coherence in the report (issue 13): a synthetic test whose coherence
# is at most 0.6 on 2.5-3.6 Hz (the bounce resonance, rig_synth --dip).
def trapezoid(y, df):
    return sum(0.5 * df * (y[i - 1] + y[i]) for i in range(1, len(y)))

dip = synth_test("dip", "--dip", "2.5,3.6,0.6", "--seed", "4")
out = os.path.join(tmp, "report-dip")
if not run([rc, "report", "--frf", dip, *missions, "--no-animations", "-o", out]).returncode:
    res = json.load(open(os.path.join(out, "results.json")))
    coh, thr = res["measured"]["coherence"], res["measured"]["coherence_min"]
    df = res["frequency_hz"][1] - res["frequency_hz"][0]
    shares = {}
    for m in res["missions"]:
        # independent of the C code: the weighted PSD of each axis kept where
        # that axis's saddle channel (either pad) is below the threshold, and
        # the trapezoid of I^2 (freq_max 20 Hz = the grid's end)
        total = low = 0
        for axis in ("saddle_x", "saddle_z"):
            g = m["psd_weighted_mean"][axis]
            flag = [min(coh[axis]["front"][i], coh[axis]["rear"][i]) < thr for i in range(len(g))]
            total += trapezoid(g, df)
            low += trapezoid([v if f else 0 for v, f in zip(g, flag)], df)
        shares[m["name"]] = low / total
        close(m["low_coherence_share_of_I2"], low / total, f"dip {m['name']} low-coherence share of I^2", 1e-9)
    print("dip: share of I^2 below coherence 0.8: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in shares.items()))
    # the bounce resonance under the dip: well above the 1 % that marks a mission
    if not all(v > 0.05 for v in shares.values()):
        fail(f"dip: shares {shares}, expected each above 5 % (the dip covers the bounce resonance)")
    txt = " ".join(subprocess.run(["pdftotext", os.path.join(out, "report.pdf"), "-"], capture_output=True,
                                  text=True).stdout.split())
    for m, v in shares.items():
        want = f"{m} \u2021 {100 * v:.2g} %"
        if want not in txt:
            fail(f"report dip: the index note lacks {want!r}")
    for want in ("Shaded: the frequencies where that panel's channel has a coherence", "threshold 0.8",
                 "these indices rest on low-coherence data", "from frequencies of coherence below 0.8"):
        if want not in txt:
            fail(f"report dip: the text lacks {want!r}")
    # the FRF figure's CSV: each panel's coherence on the grid and its bands,
    # the bands' ends half-way between the flagged grid points and the next
    rows = list(csv.reader(open(os.path.join(out, "figures", "fig01-frf.csv"))))[1:]
    for panel, axis, pad in ((0, "saddle_x", "front"), (5, "saddle_z", "rear")):
        name = f"coherence {axis} {pad} [1]"
        vals = [(float(r[2]), float(r[3])) for r in rows if r[0] == str(panel) and r[1] == name]
        bands = [(float(r[2]), float(r[3])) for r in rows if r[0] == str(panel) and r[1] == name + " below 0.8"]
        # the CSV writes 10 significant digits
        if len(vals) != len(coh[axis][pad]) or any(abs(v - c) > 1e-9 for (_, v), c in zip(vals, coh[axis][pad])):
            fail(f"dip figure panel {panel}: the coherence column is not results.json's")
        want, i = [], 0
        while i < len(vals):
            if vals[i][1] < thr:
                j = i
                while j + 1 < len(vals) and vals[j + 1][1] < thr:
                    j += 1
                lo = vals[i][0] if i == 0 else 0.5 * (vals[i - 1][0] + vals[i][0])
                hi = vals[j][0] if j + 1 == len(vals) else 0.5 * (vals[j][0] + vals[j + 1][0])
                want.append((round(lo, 9), round(hi, 9)))
                i = j
            i += 1
        # gamma^2 < 0.8 below 0.613 Hz and on the dip (2.45-3.65 Hz on the grid: the
        # coherence interpolated from 0.98 at 2.4 Hz to 0.6 at 2.5 Hz is 0.79 at 2.45 Hz)
        if [(round(a, 9), round(b, 9)) for a, b in bands] != want or want != [(0.0, 0.625), (2.425, 3.675)]:
            fail(f"dip figure panel {panel}: bands {bands}, expected {want} and [(0, 0.625), (2.425, 3.675)]")
# compare: the rig test's low coherence shaded on the model-against-measurement overlay
out = os.path.join(tmp, "compare-dip")
if not run([rc, "compare", truth, "--frf", dip, *missions[:2], "-o", out]).returncode:
    rows = list(csv.reader(open(os.path.join(out, "figures", "cmp01-frf.csv"))))[1:]
    bands = sorted({(r[0], r[2], r[3]) for r in rows if r[1].endswith(" below 0.8")})
    if len(bands) != 16 or any((b[1], b[2]) not in (("0", "0.625"), ("2.425", "3.675")) for b in bands):
        fail(f"compare dip: bands {bands}, expected 2 on each of the 8 panels")
    txt = " ".join(subprocess.run(["pdftotext", os.path.join(out, "comparison.pdf"), "-"], capture_output=True,
                                  text=True).stdout.split())
    if "Shaded: the frequencies where the coherence of dip's channel is below its threshold 0.8" not in txt:
        fail("compare dip: the overlay's caption does not say what is shaded")
    # the variant's page says which missions rest on low coherence, with report's numbers
    for m in names[:1]:   # missions[:2]: the uniform mission only
        if f"{m} \u2021 {100 * shares[m]:.2g} %" not in txt:
            fail(f"compare dip: the variant page lacks the low-coherence share of {m}")

# Byte-identical runs.
a, b = os.path.join(tmp, "rep-a"), os.path.join(tmp, "rep-b")
test = os.path.join(tmp, "noisy.yaml")
run([rc, "analyze", "--frf", test, *missions, "-o", a])
run([rc, "analyze", "--frf", test, *missions, "-o", b])
for f in sorted(os.listdir(a)):
    if open(os.path.join(a, f), "rb").read() != open(os.path.join(b, f), "rb").read():
        fail(f"{f} differs between two runs")

# Refusals: exit 2, nothing written.
def refused(args, what, needle):
    out = os.path.join(tmp, "refused")
    shutil.rmtree(out, ignore_errors=True)
    p = run([*args, "-o", out], 2)
    if os.path.exists(out):
        fail(f"{what}: wrote {out}")
    if needle not in p.stderr:
        fail(f"{what}: stderr lacks '{needle}':\n{p.stderr}")

refused([rc, "analyze", "--frf", test, *missions, "--fmax", "30"], "beyond the band", "not extrapolated")
refused([rc, "analyze", "--frf", test, *missions, "--relinearize"], "relinearize",
        "needs a vehicle model, not measured FRFs: it linearises the model again at every speed node of each mission, "
        "and noisy is one measurement at one pad speed (20 m/s)")
refused([rc, "analyze", "--frf", test, truth, *missions], "both sources", "not both")
# tests at several pad speeds are not combined: a second --frf is refused
# (the noisy test at 20 m/s and the exact one, also 20 m/s: the refusal does not look at the speeds)
for cmd in (["analyze"], ["report", "--no-animations"], ["fit", truth, "--vary", "suspension.front.damping=200:4000"]):
    refused([rc, *cmd, "--frf", test, "--frf", os.path.join(tmp, "exact.yaml"), *missions], f"{cmd[0]} with two tests",
            f"ridecomfort {cmd[0]}: error: --frf: expected one rig test, found {os.path.join(tmp, 'exact.yaml')} after "
            f"{test}: a test's FRFs, measured at one pad speed, serve every mission speed, and tests at several pad "
            "speeds are not combined")
refused([rc, "analyze", "--frf", os.path.join(src, "tests/data/bad-rig/wrong-count.yaml"), *missions],
        "malformed UFF", "wrong-count.uff:16:1: error: UFF 58 record 12: expected 12 values")
refused([rc, "analyze", "--frf", os.path.join(src, "tests/data/bad-rig/unknown-units.yaml"), *missions],
        "unknown units", "unknown-units.uff:11:1: error: UFF 58 record 9")

# fit: the reference scooter fitted to the synthetic tests of the perturbed one.
def simple_yaml(path):
    """Key paths of the scalar entries of a block-style YAML file (no flow, no lists)."""
    out, stack = {}, []
    for line in open(path):
        body = line.split("#", 1)[0].rstrip()
        if not body.strip() or ":" not in body:
            continue
        indent = len(body) - len(body.lstrip())
        key, _, val = body.strip().partition(":")
        while stack and stack[-1][0] >= indent:
            stack.pop()
        if val.strip():
            out[".".join([k for _, k in stack] + [key])] = val.strip()
        else:
            stack.append((indent, key))
    return out

want = {k: float(v) for k, v in simple_yaml(truth).items() if k.startswith("suspension.")}
vary = []
for path in ("suspension.front.stiffness", "suspension.front.damping", "suspension.rear.stiffness", "suspension.rear.damping"):
    vary += ["--vary", path + ("=5000:40000" if path.endswith("stiffness") else "=200:4000")]
start = os.path.join(src, "vehicles/scooter150.yaml")
for name in ("noisy", "magphase-uneven"):
    out = os.path.join(tmp, "fit-" + name)
    p = run([rc, "fit", start, "--frf", os.path.join(tmp, name + ".yaml"), *vary, "-o", out])
    if p.returncode:
        continue
    fit = json.load(open(os.path.join(out, "fit.json")))
    for par in fit["parameters"]:
        err = abs(par["value"] - want[par["path"]])
        print(f"{name} {par['path']}: fitted {par['value']:.6g} +- {par['ci95']:.3g} (95 %), true {want[par['path']]:g}, "
              f"error {err:.3g}, start {par['start']:g}")
        if not err <= par["ci95"]:
            fail(f"{name} {par['path']}: |{par['value']:.6g} - {want[par['path']]:g}| = {err:.3g} beyond the interval {par['ci95']:.3g}")
        if not par["ci95"] < 0.02 * abs(par["value"]):
            fail(f"{name} {par['path']}: interval {par['ci95']:.3g} wider than 2 % of the value")
    # the residual at the solution is the noise: 1/sqrt(2 N) with N = 40 averages = 0.112
    if not abs(fit["weighted_rms"] - 0.1118) <= 0.01:
        fail(f"{name}: weighted rms residual {fit['weighted_rms']:.4g}, expected the noise level 0.112 +- 0.01")
    fitted = simple_yaml(os.path.join(out, "fitted.yaml"))
    if sorted(k for k in fitted if k != "extends") != sorted(want) or fitted["extends"].split("/")[-1] != "scooter150.yaml":
        fail(f"{name}: fitted.yaml keys {sorted(fitted)}")
    for f in ("fit-report.pdf", "figures/fit-frf.pdf", "figures/fit-frf.csv"):
        if not os.path.getsize(os.path.join(out, f)) > 1000:
            fail(f"{name}: {f} missing or empty")
    # the fitted variant is a valid vehicle whose indices are the perturbed vehicle's
    if not run([rc, "analyze", os.path.join(out, "fitted.yaml"), *missions, "-o", out + "-analysis"]).returncode:
        got = indices(out + "-analysis")
        for m in names:
            close(float(got[m]["I0 [m/s^2/sqrt(m^3)]"]), float(model[m]["I0 [m/s^2/sqrt(m^3)]"]), f"fitted {name} {m} I0", 5e-3)

# fit: the dip test's bands on the fit figure, at the measured points (0.1 Hz apart from 0.1 Hz:
# flagged 0.1-0.6 Hz and 2.5-3.6 Hz), and the perturbed keys within their intervals
out = os.path.join(tmp, "fit-dip")
if not run([rc, "fit", os.path.join(src, "vehicles/scooter150.yaml"), "--frf", dip, *vary, "-o", out]).returncode:
    rows = list(csv.reader(open(os.path.join(out, "figures", "fit-frf.csv"))))[1:]
    bands = sorted({(r[0], round(float(r[2]), 9), round(float(r[3]), 9)) for r in rows if r[1].endswith(" below 0.8")})
    # 6 panels shaded (|H| and phase of saddle z, |H| of saddle x, each pad), two bands each
    if len(bands) != 12 or any((b[1], b[2]) not in ((0.1, 0.65), (2.45, 3.65)) for b in bands):
        fail(f"fit dip: bands {bands}, expected (0.1, 0.65) and (2.45, 3.65) on 6 panels")
    for par in json.load(open(os.path.join(out, "fit.json")))["parameters"]:
        if not abs(par["value"] - want[par["path"]]) <= par["ci95"]:
            fail(f"fit dip {par['path']}: {par['value']:.6g} +- {par['ci95']:.3g}, true {want[par['path']]:g}")

# A rig that does not roll the wheels (speed: 0): fit runs the model at --speed (1 m/s).
still = synth_test("still", "--speed", "1", "--seed", "5")
text = open(still).read().replace("speed: 1   #", "speed: 0   # not rolling;")
open(still, "w").write(text)
out = os.path.join(tmp, "fit-still")
if not run([rc, "fit", start, "--frf", still, *vary, "-o", out]).returncode:
    fit = json.load(open(os.path.join(out, "fit.json")))
    if fit["model_speed_mps"] != 1:
        fail(f"non-rolling fit at {fit['model_speed_mps']} m/s, expected --speed's default 1")
    for par in fit["parameters"]:
        if not abs(par["value"] - want[par["path"]]) <= par["ci95"]:
            fail(f"non-rolling fit {par['path']}: {par['value']:.6g} +- {par['ci95']:.3g}, true {want[par['path']]:g}")

# not identifiable: a key the FRFs do not see, a truth outside the bounds
def not_identifiable(extra, needle):
    out = os.path.join(tmp, "fit-refused")
    shutil.rmtree(out, ignore_errors=True)
    p = run([rc, "fit", start, "--frf", os.path.join(tmp, "noisy.yaml"), *extra, "-o", out], 3)
    if os.path.exists(out):
        fail(f"fit {extra}: wrote {out}")
    if needle not in p.stderr:
        fail(f"fit {extra}: stderr lacks '{needle}':\n{p.stderr}")

# the bump-stop stiffness acts only beyond the stroke, not about the trim
not_identifiable(["--vary", "suspension.front.stiffness=5000:40000", "--vary", "suspension.front.bumper_stiffness=1e4:1e7"],
                 "the FRFs hardly depend on suspension.front.bumper_stiffness")
not_identifiable(["--vary", "suspension.front.stiffness=16500:40000"] + vary[2:],
                 "suspension.front.stiffness = 16500 reached its bound")
out = os.path.join(tmp, "fit-refused")
shutil.rmtree(out, ignore_errors=True)
p = run([rc, "fit", start, "--frf", os.path.join(tmp, "noisy.yaml"), "--vary", "suspension.front.stifness=1:2", "-o", out], 2)
if "did you mean 'stiffness'" not in p.stderr or os.path.exists(out):
    fail(f"fit with a misspelt path: {p.stderr}")

# Channels on their own frequency axes: the noisy test (0.1-25 Hz every 0.1 Hz)
# with its saddle_z FRFs and coherences (node 1, direction 3) taken from a
# second synthetic test on 0.15-22.9 Hz every 0.13 Hz (seed 2). The usable band
# is the intersection, 0.15-22.9 Hz; each channel is interpolated from its own
# points; fit uses each channel's measured points only.
def uff_datasets(path):
    return datasets(open(path).read())

def is_saddle_z(ds):
    f = ds[6].split()
    return ds[0].strip() == "58" and f[5] == "1" and f[6] in ("3", "-3")

other = synth_test("axis-b", "--fmin", "0.15", "--df", "0.13", "--fmax", "22.9", "--seed", "2")
a_sets = [d for d in uff_datasets(os.path.join(tmp, "noisy.uff")) if not is_saddle_z(d)]
b_sets = [d for d in uff_datasets(os.path.join(tmp, "axis-b.uff")) if is_saddle_z(d)]
with open(os.path.join(tmp, "two-axes.uff"), "w") as f:
    for d in a_sets + b_sets:
        f.write("    -1\n" + "\n".join(d) + "\n    -1\n")
open(os.path.join(tmp, "two-axes.yaml"), "w").write(open(test).read().replace("data: noisy.uff", "data: two-axes.uff"))
two = os.path.join(tmp, "two-axes.yaml")
out = os.path.join(tmp, "frf-two-axes")
if not run([rc, "analyze", "--frf", two, *missions, "-o", out]).returncode:
    res = json.load(open(os.path.join(out, "results.json")))
    band = res["measured"]["band_hz"]
    if [round(x, 9) for x in band] != [0.15, 22.9]:
        fail(f"two axes: band {band}, expected the intersection [0.15, 22.9]")
    got = indices(out)
    for m in ("uniform", "mean-speed"):
        for key in ("I0 [m/s^2/sqrt(m^3)]", "Q0"):
            close(float(got[m][key]), float(model[m][key]), f"two axes {m} {key}", 5e-3)
    print("two axes: I0 uniform %s (model %s)" % (got["uniform"]["I0 [m/s^2/sqrt(m^3)]"], model["uniform"]["I0 [m/s^2/sqrt(m^3)]"]))
refused([rc, "analyze", "--frf", two, *missions, "--fmax", "23"], "two axes beyond the intersection", "not extrapolated")
def check_fit_two_axes(test_path, name, what):
    """fit of the two-axes test: the residual count of the two frequency axes,
    every parameter within its ci95 of the truth, the rms at the noise level."""
    out = os.path.join(tmp, name)
    if run([rc, "fit", start, "--frf", test_path, *vary, "-o", out]).returncode:
        return
    fit = json.load(open(os.path.join(out, "fit.json")))
    # residuals at measured points only: 14 channels x 228 points of 0.2-22.9 Hz (every 0.1 Hz) and the two
    # saddle_z channels x 176 points of 0.15-22.9 Hz (every 0.13 Hz), two residuals each
    if fit["residuals"] != 2 * (14 * 228 + 2 * 176):
        fail(f"{what}: fit used {fit['residuals']} residuals, expected {2 * (14 * 228 + 2 * 176)}")
    for par in fit["parameters"]:
        if not abs(par["value"] - want[par["path"]]) <= par["ci95"]:
            fail(f"{what} fit {par['path']}: {par['value']:.6g} +- {par['ci95']:.3g}, true {want[par['path']]:g}")
    if not abs(fit["weighted_rms"] - 0.1118) <= 0.01:
        fail(f"{what}: weighted rms residual {fit['weighted_rms']:.4g}, expected the noise level 0.112 +- 0.01")

check_fit_two_axes(two, "fit-two-axes", "two axes")
# The same two axes as two CSV files (the CSV layout has one frequency axis
# per file; `data` lists several files): every channel but saddle_z from the
# noisy test, saddle_z from axis-b, written from what the UFF reader stored
# (rig_dump, %.17g). analyze and fit must give what they gave on two-axes.uff.
def dump_channels(yaml_path):
    lines = subprocess.run([dump, yaml_path], capture_output=True, text=True, check=True).stdout.split("\n")
    outs = lines[0].split()[1:]
    rows = [list(map(float, l.split())) for l in lines[2:] if l.strip()]
    return outs, rows

def write_csv(path, outs, rows, keep):
    cols, head = [], ["frequency_hz"]
    for o, name in enumerate(outs):
        if not keep(name):
            continue
        unit = "N/m" if name.endswith("tyre_load") else "(m/s^2)/m"
        for k, pad in enumerate(("front", "rear")):
            q = 1 + 3 * (2 * o + k)
            cols += [q, q + 1, q + 2]
            head += [f"{name}_{pad}_re [{unit}]", f"{name}_{pad}_im [{unit}]", f"{name}_{pad}_coherence"]
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for r in rows:
            f.write(",".join([repr(r[0])] + [repr(r[c]) for c in cols]) + "\n")

outs_a, rows_a = dump_channels(os.path.join(tmp, "noisy.yaml"))
outs_b, rows_b = dump_channels(os.path.join(tmp, "axis-b.yaml"))
write_csv(os.path.join(tmp, "two-a.csv"), outs_a, rows_a, lambda n: n != "saddle_z")
write_csv(os.path.join(tmp, "two-b.csv"), outs_b, rows_b, lambda n: n == "saddle_z")
res_two = json.load(open(os.path.join(tmp, "frf-two-axes", "results.json")))
two_csv = os.path.join(tmp, "two-csv.yaml")
with open(two_csv, "w") as f:
    f.write("data: [two-a.csv, two-b.csv]\nwheelbase: %r\nspeed: 20\nstatic_tyre_load: [%r, %r]\n"
            % (res_two["wheelbase_m"], *res_two["missions"][0]["static_tyre_load_N"]))
out = os.path.join(tmp, "frf-two-csv")
if not run([rc, "analyze", "--frf", two_csv, *missions, "-o", out]).returncode:
    res = json.load(open(os.path.join(out, "results.json")))
    if [round(x, 9) for x in res["measured"]["band_hz"]] != [0.15, 22.9]:
        fail(f"two CSV files: band {res['measured']['band_hz']}, expected [0.15, 22.9]")
    got, ref = indices(out), indices(os.path.join(tmp, "frf-two-axes"))
    for m in names:
        for key in ("I0 [m/s^2/sqrt(m^3)]", "Q0", "adhesion_front", "adhesion_rear"):
            # the same numbers read from CSV (repr: exact) instead of UFF: equal up to the output's rounding
            close(float(got[m][key]), float(ref[m][key]), f"two CSV files {m} {key}", 1e-9)
    print("two CSV files: I0 uniform %s (two-axes UFF %s)" % (got["uniform"]["I0 [m/s^2/sqrt(m^3)]"],
                                                            ref["uniform"]["I0 [m/s^2/sqrt(m^3)]"]))
check_fit_two_axes(two_csv, "fit-two-csv", "two CSV files")
# a channel in two files, and files of two formats: refused at their line
write_csv(os.path.join(tmp, "dup-b.csv"), outs_b, rows_b, lambda n: n in ("saddle_z", "saddle_x"))
open(os.path.join(tmp, "dup-csv.yaml"), "w").write(open(two_csv).read().replace("two-b.csv", "dup-b.csv"))
refused([rc, "analyze", "--frf", os.path.join(tmp, "dup-csv.yaml"), *missions], "a channel in two CSV files",
        "dup-b.csv:1:1: error: outputs.saddle_x: expected one FRF to the front pad in the data, found another here")
open(os.path.join(tmp, "mixed.yaml"), "w").write(open(two_csv).read().replace("two-b.csv", "noisy.uff"))
refused([rc, "analyze", "--frf", os.path.join(tmp, "mixed.yaml"), *missions], "CSV and UFF files in one test",
        "mixed.yaml:1:19: error: data[1]: expected a CSV file as data[0] (one format per test), found noisy.uff")

# axes that do not overlap: refused
synth_test("axis-c", "--fmin", "26", "--fmax", "30", "--seed", "3")
c_sets = [d for d in uff_datasets(os.path.join(tmp, "axis-c.uff")) if is_saddle_z(d)]
with open(os.path.join(tmp, "no-overlap.uff"), "w") as f:
    for d in a_sets + c_sets:
        f.write("    -1\n" + "\n".join(d) + "\n    -1\n")
open(os.path.join(tmp, "no-overlap.yaml"), "w").write(open(test).read().replace("data: noisy.uff", "data: no-overlap.uff"))
refused([rc, "analyze", "--frf", os.path.join(tmp, "no-overlap.yaml"), *missions], "axes without overlap",
        "expected frequencies overlapping those of every other FRF")

# Indexed parameter paths (the design studies' geometry.swingarm_pivot[1],
# suspension.rear.curve[2][1]): tests/data/progressive-rear.yaml fitted to the
# synthetic test of tests/data/rig/progressive-perturbed.yaml, whose moved
# pivot height and curve point this check reads from that file, not from here.
import yaml
ptruth = os.path.join(src, "tests/data/rig/progressive-perturbed.yaml")
pt = yaml.safe_load(open(ptruth))
pwant = {"geometry.swingarm_pivot[1]": pt["geometry"]["swingarm_pivot"][1],
         "suspension.rear.curve[2][1]": pt["suspension"]["rear"]["curve"][2][1]}
run([synth, ptruth, os.path.join(tmp, "progressive")])
pstart = os.path.join(src, "tests/data/progressive-rear.yaml")
out = os.path.join(tmp, "fit-indexed")
if not run([rc, "fit", pstart, "--frf", os.path.join(tmp, "progressive.yaml"), "--vary", "geometry.swingarm_pivot[1]=0.3:0.45",
            "--vary", "suspension.rear.curve[2][1]=1000:3000", "-o", out]).returncode:
    for par in json.load(open(os.path.join(out, "fit.json")))["parameters"]:
        err = abs(par["value"] - pwant[par["path"]])
        print(f"indexed {par['path']}: fitted {par['value']:.6g} +- {par['ci95']:.3g} (95 %), true {pwant[par['path']]:g}, "
              f"start {par['start']:g}")
        if not err <= par["ci95"] or not par["ci95"] < 0.02 * abs(par["value"]):
            fail(f"indexed {par['path']}: {par['value']:.6g} +- {par['ci95']:.3g}, true {pwant[par['path']]:g}")
    # fitted.yaml writes the whole sequences, the other items as in the start file
    fy = yaml.safe_load(open(os.path.join(out, "fitted.yaml")))
    base = yaml.safe_load(open(pstart))
    # the pivot's x as in the start file, which has it from the vehicle it extends
    pivot_x = yaml.safe_load(open(os.path.join(os.path.dirname(pstart), base["extends"])))["geometry"]["swingarm_pivot"][0]
    piv, curve = fy["geometry"]["swingarm_pivot"], fy["suspension"]["rear"]["curve"]
    if len(piv) != 2 or piv[0] != pivot_x or curve[:2] != base["suspension"]["rear"]["curve"][:2] or curve[2][0] != 0.08:
        fail(f"fitted.yaml sequences {piv} {curve}")
    if not (abs(piv[1] - pwant["geometry.swingarm_pivot[1]"]) < 1e-3 and
            abs(curve[2][1] - pwant["suspension.rear.curve[2][1]"]) < 30):
        fail(f"fitted.yaml values {piv} {curve}")
    # it is a valid vehicle whose FRFs are the prototype's: the indices agree
    run([rc, "analyze", ptruth, *missions[:2], "-o", out + "-truth"])
    if not run([rc, "analyze", os.path.join(out, "fitted.yaml"), *missions[:2], "-o", out + "-analysis"]).returncode:
        got, ref = indices(out + "-analysis"), indices(out + "-truth")
        close(float(got["uniform"]["I0 [m/s^2/sqrt(m^3)]"]), float(ref["uniform"]["I0 [m/s^2/sqrt(m^3)]"]), "indexed fit I0", 5e-3)
p = run([rc, "fit", pstart, "--frf", os.path.join(tmp, "progressive.yaml"), "--vary", "geometry.swingarm_pivot[2]=0.3:0.45",
         "-o", os.path.join(tmp, "fit-badindex")], 2)
if "expected an index from 0 to 1, found [2]" not in p.stderr or os.path.exists(os.path.join(tmp, "fit-badindex")):
    fail(f"fit with an index past the end: {p.stderr}")

# The shipped example (vehicles/rig/): the README's worked example.
proto = os.path.join(src, "vehicles/rig/prototype.yaml")
rig = os.path.join(src, "vehicles/rig/scooter150-rig.yaml")
ex_missions = missions[:2] + missions[-2:]   # uniform and urban
run([rc, "analyze", proto, *ex_missions, "-o", os.path.join(tmp, "ex-model")])
run([rc, "analyze", "--frf", rig, *ex_missions, "-o", os.path.join(tmp, "ex-frf")])
a, b = indices(os.path.join(tmp, "ex-model")), indices(os.path.join(tmp, "ex-frf"))
for m in ("uniform", "urban"):
    close(float(b[m]["I0 [m/s^2/sqrt(m^3)]"]), float(a[m]["I0 [m/s^2/sqrt(m^3)]"]), f"example {m} I0", 5e-3)
out = os.path.join(tmp, "ex-fit")
if not run([rc, "fit", start, "--frf", rig, *vary, "-o", out]).returncode:
    want = {k: float(v) for k, v in simple_yaml(proto).items() if k.startswith("suspension.")}
    for par in json.load(open(os.path.join(out, "fit.json")))["parameters"]:
        if not abs(par["value"] - want[par["path"]]) <= par["ci95"]:
            fail(f"example fit {par['path']}: {par['value']:.6g} +- {par['ci95']:.3g}, prototype {want[par['path']]:g}")

# report of the measured vehicle, and the model against the measurement in compare
out = os.path.join(tmp, "ex-report")
if not run([rc, "report", "--frf", rig, *ex_missions, "--no-animations", "-o", out]).returncode:
    res = json.load(open(os.path.join(out, "results.json")))
    if res["frf_source"] != "measured" or not os.path.getsize(os.path.join(out, "report.pdf")) > 10000:
        fail("report --frf: results.json not measured or report.pdf missing")
    if any(f.endswith("sensitivity.pdf") for f in os.listdir(os.path.join(out, "figures"))):
        fail("report --frf drew a sensitivity map (needs a model)")
    # the text describes the measured FRFs, not a model: title page (test file,
    # channels, band), the FRF caption (no mode markers) and the method
    txt = " ".join(subprocess.run(["pdftotext", os.path.join(out, "report.pdf"), "-"], capture_output=True,
                                  text=True).stdout.split())
    for want in ("Rig test file: " + rig, "Measured FRFs of the rig test scooter150-rig (no vehicle model): channels "
                 "saddle_x, saddle_z", "measured band 0.2–25 Hz", "per unit pad displacement", "no modes are marked",
                 "Measured FRFs. No vehicle model", "p the rig's pad distance", "The measured FRFs serve every mission speed",
                 "Measured FRFs, coherence threshold 0.8: share of", "No mission takes more than 1 %"):
        if want not in txt:
            fail(f"report --frf: the text lacks {want!r}")
    for model in ("Vehicle file:", "dashed lines mark", "multibody model", "linearised at its mean speed",
                  "wheelbase at trim"):
        if model in txt:
            fail(f"report --frf: the text still describes the model: {model!r}")
out = os.path.join(tmp, "ex-compare")
if not run([rc, "compare", proto, "--frf", rig, *ex_missions, "-o", out]).returncode:
    cmpj = json.load(open(os.path.join(out, "comparison.json")))
    text = json.dumps(cmpj)
    if "scooter150-rig" not in text:
        fail("compare --frf: the rig test is not in comparison.json")
    for f in ("comparison.csv", "summary.md"):
        if "nan" in open(os.path.join(out, f)).read().lower():
            fail(f"compare --frf: NaN in {f}")
refused([rc, "report", "--frf", rig, proto, *ex_missions], "report with both", "not both")

shutil.rmtree(tmp, ignore_errors=True)
if failures:
    print(f"{failures} failure(s)")
    sys.exit(1)
print("rig checks passed")
