#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Independent re-computation of `ridecomfort analyze` from `ridecomfort
# linearize` output, in plain Python (no code shared with the C library):
# FRFs by Gaussian elimination, wheelbase filtering, road PSDs, mission means
# by direct quadrature over speed (Simpson in 1/V), ISO 2631 weighting from
# the formulas of conventions.md, and the indices. Agreement within 0.5 %.
# Usage: check_analyze.py RIDECOMFORT SOURCE_DIR
import cmath, json, math, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linear_frf import frf, road_psd  # noqa: E402

rc, src = sys.argv[1], sys.argv[2]
vehicle = os.path.join(src, "vehicles/scooter150.yaml")
names = ["uniform", "mean-speed", "main-road", "urban"]
missions = [os.path.join(src, "vehicles/missions", n + ".yaml") for n in names]
out = tempfile.mkdtemp()
args = [rc, "analyze", vehicle, "-o", out]
for m in missions:
    args += ["--mission", m]
subprocess.run(args, check=True)
res = json.load(open(os.path.join(out, "results.json")))
freq = res["frequency_hz"]
failures = 0

def close(got, want, what, rtol=5e-3, atol=0.0):
    global failures
    if not abs(got - want) <= atol + rtol * abs(want):
        failures += 1
        print(f"FAIL {what}: ridecomfort {got:.6g}, independent {want:.6g}")

def linearize(speed):
    p = subprocess.run([rc, "linearize", vehicle, "--speed", repr(speed)], check=True, capture_output=True, text=True)
    return json.loads(p.stdout)

def weighting(f, kind):
    s = 2j * math.pi * f
    if kind == "Wk":
        p = (0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91)
    else:  # Wd
        p = (0.4, 100, 2.0, 2.0, 0.63, None, None, None, None)
    w1, w2, w3, w4 = (2 * math.pi * x for x in p[:4])
    H = s * s / (s * s + math.sqrt(2) * w1 * s + w1 * w1)
    H *= w2 * w2 / (s * s + math.sqrt(2) * w2 * s + w2 * w2)
    H *= (1 + s / w3) / (1 + s / (p[4] * w4) + s * s / (w4 * w4))
    if p[5]:
        w5, w6 = 2 * math.pi * p[5], 2 * math.pi * p[7]
        H *= (s * s + w5 * s / p[6] + w5 * w5) / (s * s + w6 * s / p[8] + w6 * w6)
    return abs(H)

def beta_pdf(V, a, b, lo=5.0, hi=35.0):
    if V <= lo or V >= hi:
        return 0.0 if (a > 1 or b > 1) else 1 / (hi - lo)
    L = hi - lo
    lnB = math.lgamma(a) + math.lgamma(b) - math.lgamma(a + b)
    return math.exp((a - 1) * math.log(V - lo) + (b - 1) * math.log(hi - V) - lnB - (a + b - 1) * math.log(L))

# FRF at the reported speed
lin20 = linearize(res["frf_speed_mps"])
for i in range(1, len(freq), 40):
    h = frf(lin20, freq[i])
    for name in ("saddle_x", "saddle_z"):
        for k, inp in enumerate(("front", "rear")):
            got = complex(res["frf"][name][inp]["re"][i], res["frf"][name][inp]["im"][i])
            close(abs(got - h[name][k]), 0, f"frf {name} {inp} {freq[i]} Hz", rtol=0, atol=5e-3 * abs(h[name][k]))
# correlated FRF magnitudes at the listed speeds
p20 = lin20["wheelbase_m"]
for s, V in enumerate(res["speeds_mps"]):
    for i in range(1, len(freq), 50):
        h = frf(lin20, freq[i])["saddle_z"]
        want = abs(h[0] + h[1] * cmath.exp(-2j * math.pi * freq[i] * p20 / V))
        close(res["correlated_frf_magnitude"]["saddle_z"][s][i], want, f"|H*z| at {V} m/s, {freq[i]} Hz")

params = {"uniform": (1, 1), "mean-speed": (4, 4), "main-road": (4.59, 1.97), "urban": (1.97, 4.59)}
for m in res["missions"]:
    a, b = params[m["name"]]
    lin = linearize(m["linearization_speed_mps"])
    p = lin["wheelbase_m"]
    # Simpson in u = 1/V, 2000 intervals
    N = 2000
    ua, ub = 1 / 35.0, 1 / 5.0
    us = [ua + (ub - ua) * j / N for j in range(N + 1)]
    ws = [(1 if j in (0, N) else 4 if j % 2 else 2) * (ub - ua) / (3 * N) for j in range(N + 1)]
    gx, gz = [], []
    for i, f in enumerate(freq):
        h = frf(lin, f)
        sx = sz = 0.0
        for u, wq in zip(us, ws):
            V = 1 / u
            dens = beta_pdf(V, a, b) / (u * u)
            if dens == 0:
                continue
            rot = cmath.exp(-2j * math.pi * f * p / V)
            G = road_psd(f, V)
            sx += wq * dens * abs(h["saddle_x"][0] + h["saddle_x"][1] * rot) ** 2 * G
            sz += wq * dens * abs(h["saddle_z"][0] + h["saddle_z"][1] * rot) ** 2 * G
        gx.append(sx)
        gz.append(sz)
    for i in range(20, len(freq), 40):
        close(m["psd_mean"]["saddle_z"][i], gz[i], f"{m['name']} mean PSD z at {freq[i]} Hz")
        close(m["psd_mean"]["saddle_x"][i], gx[i], f"{m['name']} mean PSD x at {freq[i]} Hz")
    # indices, trapezoid up to 20 Hz
    df = freq[1] - freq[0]
    lx = [1.96 * weighting(f, "Wd") ** 2 * x for f, x in zip(freq, gx)]
    lz = [weighting(f, "Wk") ** 2 * z for f, z in zip(freq, gz)]
    trap = lambda y: sum(0.5 * df * (y[i] + y[i + 1]) for i in range(len(y) - 1))
    I = math.sqrt(trap([x + z for x, z in zip(lx, lz)]))
    Q = trap([x * x + z * z for x, z in zip(lx, lz)]) ** 0.25
    close(m["I"], I, f"{m['name']} I")
    close(m["I0"], I / math.sqrt(64e-6), f"{m['name']} I0")
    close(m["Q"], Q, f"{m['name']} Q")
    close(m["Q0"], Q / math.sqrt(64e-6), f"{m['name']} Q0")
    print(f"{m['name']}: I0 {m['I0']:.2f} (independent {I / math.sqrt(64e-6):.2f}), Q0 {m['Q0']:.2f} ({Q / math.sqrt(64e-6):.2f})")
print(f"{failures} failures")
sys.exit(1 if failures else 0)
