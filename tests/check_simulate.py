#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Issue 12's "Checked by": the frequency-domain PSDs that `ridecomfort
# simulate` sets beside its Welch PSDs (simulation.json frequency_domain_psd,
# very good and average roads) re-computed independently from `ridecomfort
# linearize` at the mission's mean speed (20 m/s), in plain Python: FRFs by
# Gaussian elimination, wheelbase filtering, the paper's road PSD (eq. 19,
# n1 = 2, n2 = 1.5, S0 per class), the beta(4, 4) mean by Simpson in 1/V
# (check_analyze.py's method). Agreement within 0.1 % at every Welch bin from
# 0.25 Hz (measured: 3.6e-7 at worst; the library's own speed quadrature
# against 2000 Simpson intervals here).
# Also: the same seed twice gives byte-identical simulation.json, another seed
# a different one.
# Usage: check_simulate.py RIDECOMFORT SOURCE_DIR
import cmath, filecmp, json, math, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linear_frf import frf, road_psd  # noqa: E402
rc, src = sys.argv[1], sys.argv[2]
vehicle = os.path.join(src, "vehicles/scooter150.yaml")
mission = os.path.join(src, "vehicles/missions/mean-speed.yaml")
tmp = tempfile.mkdtemp()
failures = 0


def run(name, seed):
    out = os.path.join(tmp, name)
    subprocess.run([rc, "simulate", vehicle, "--mission", mission, "--road", "very_good,average", "--seed",
                    str(seed), "-q", "-o", out], check=True)
    return out


def beta_pdf(V, a=4.0, b=4.0, lo=5.0, hi=35.0):
    if V <= lo or V >= hi:
        return 0.0
    L = hi - lo
    lnB = math.lgamma(a) + math.lgamma(b) - math.lgamma(a + b)
    return math.exp((a - 1) * math.log(V - lo) + (b - 1) * math.log(hi - V) - lnB - (a + b - 1) * math.log(L))


a = run("a", 1)
b = run("b", 1)
c = run("c", 2)
for name in ("simulation.json", "psd.csv", "psd-average.csv", "time_history.csv"):
    if not filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False):
        failures += 1
        print(f"FAIL same seed: {name} differs")
if filecmp.cmp(os.path.join(a, "simulation.json"), os.path.join(c, "simulation.json"), shallow=False):
    failures += 1
    print("FAIL seed 2 gives the same simulation.json as seed 1")

sim = json.load(open(os.path.join(a, "simulation.json")))
p = subprocess.run([rc, "linearize", vehicle, "--speed", "20"], check=True, capture_output=True, text=True)
lin = json.loads(p.stdout)
L = lin["wheelbase_m"]
freq = sim["frequency_hz"]
N = 2000
ua, ub = 1 / 35.0, 1 / 5.0
us = [ua + (ub - ua) * j / N for j in range(N + 1)]
ws = [(1 if j in (0, N) else 4 if j % 2 else 2) * (ub - ua) / (3 * N) for j in range(N + 1)]
worst = 0.0
for road in sim["roads"]:
    S0 = road["road"]["S0"]
    for i, f in enumerate(freq):
        if f <= 0:
            continue
        h = frf(lin, f)
        g = {"saddle_x": 0.0, "saddle_z": 0.0}
        for u, wq in zip(us, ws):
            V = 1 / u
            dens = beta_pdf(V) / (u * u)
            if dens == 0:
                continue
            rot = cmath.exp(-2j * math.pi * f * L / V)
            for k in g:
                g[k] += wq * dens * abs(h[k][0] + h[k][1] * rot) ** 2 * road_psd(f, V, S0)
        for k in g:
            got = road["frequency_domain_psd"][k][i]
            err = abs(got - g[k]) / g[k]
            worst = max(worst, err)
            if err > 1e-3:
                failures += 1
                print(f"FAIL {road['road']['class']} {k} at {f} Hz: ridecomfort {got:.6g}, independent {g[k]:.6g}")
print(f"frequency_domain_psd against linearize + Python quadrature: worst relative difference {worst:.2e} "
      f"({len(sim['roads'])} roads, {len(freq) - 1} bins, 2 axes); same seed byte-identical, seed 2 different")
print(f"{failures} failures")
sys.exit(1 if failures else 0)
