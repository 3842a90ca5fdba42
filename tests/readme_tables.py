#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's side-by-side tables (paper against ours: Table 1, Table 3
# absolute and ratios, Fig. 12 trend signs) regenerated from the tool's own
# output: `ridecomfort modes --json` and `ridecomfort analyze` (results.json)
# on vehicles/scooter150.yaml, the Fig. 12 designs as `extends:` variants of
# it. The tables live in README.md between the markers
# <!-- paper-tables:begin --> and <!-- paper-tables:end -->.
# Usage: readme_tables.py RIDECOMFORT SOURCE_DIR [--write]
#   without --write: exit 1 (and print a diff) when README.md differs.
import difflib, json, os, shutil, subprocess, sys, tempfile

rc, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
write = "--write" in sys.argv[3:]
vehicle = os.path.join(src, "vehicles", "scooter150.yaml")
names = ["uniform", "mean-speed", "main-road", "urban"]
labels = {"uniform": "uniform", "mean-speed": "mean-speed", "main-road": "main road", "urban": "urban"}
mission = {n: os.path.join(src, "vehicles", "missions", n + ".yaml") for n in names}
tmp = tempfile.mkdtemp(prefix="rc-readme-")

# Cossalter et al. (2006): Table 1, Table 3
paper_modes = [("bounce", 2.74, 30), ("pitch", 3.53, 33), ("rear hop", 7.10, 70), ("front hop", 13.78, 39)]
paper_I0 = {"uniform": 315.0, "mean-speed": 316.8, "main-road": 345.4, "urban": 280.1}
paper_Q0 = {"uniform": 16.6, "mean-speed": 16.3, "main-road": 19.0, "urban": 13.8}


def run(args):
    return subprocess.run([rc] + args, check=True, capture_output=True, text=True).stdout


def analyze(vfile, missions, out):
    args = ["analyze", vfile, "-o", out]
    for m in missions:
        args += ["--mission", mission[m]]
    run(args)
    with open(os.path.join(out, "results.json")) as f:
        return json.load(f)


def variant(key, value, tag):
    """A vehicle file extending the reference scooter with one suspension value."""
    part, field = key.split(".")
    path = os.path.join(tmp, f"{tag}.yaml")
    with open(path, "w") as f:
        f.write(f"extends: {vehicle}\nsuspension:\n  {part}:\n    {field}: {value}\n")
    return path


def main_road_I0(key=None, value=None):
    vfile = vehicle if key is None else variant(key, value, f"{key}-{value}")
    res = analyze(vfile, ["main-road"], os.path.join(tmp, os.path.basename(vfile) + ".out"))
    return res["missions"][0]["I0"]


lines = []
modes = json.loads(run(["modes", vehicle, "--speed", "20", "--json"]))["modes"]
lines.append("Table 1 (modes of the damped system at 20 m/s), `ridecomfort modes vehicles/scooter150.yaml`:")
lines.append("")
lines.append("| mode      | paper Hz | ours Hz | paper ζ | ours ζ |")
lines.append("|-----------|---------:|--------:|--------:|-------:|")
for name, hz, zeta in paper_modes:
    m = next(x for x in modes if x["name"] == name)
    lines.append(f"| {name:<9} | {hz:<8.2f} | {m['frequency_hz']:<7.2f} | {str(zeta) + ' %':<7} | {100 * m['damping_ratio']:.1f} % |")
lines.append("")

res = analyze(vehicle, names, os.path.join(tmp, "table3"))
idx = {m["name"]: m for m in res["missions"]}
lines.append("Table 3 (5-35 m/s, average road), `ridecomfort analyze vehicles/scooter150.yaml")
lines.append("--mission vehicles/missions/{uniform,mean-speed,main-road,urban}.yaml -o DIR`:")
lines.append("")
lines.append("| mission    | paper I0 | ours I0 | ours / paper | paper Q0 | ours Q0 | I0 / mean-speed (paper, ours) | Q0 / mean-speed (paper, ours) |")
lines.append("|------------|---------:|--------:|-------------:|---------:|--------:|------------------|------------------|")
b = idx["mean-speed"]
for n in names:
    m = idx[n]
    rI = (f"{paper_I0[n] / paper_I0['mean-speed']:.3f}, {m['I0'] / b['I0']:.3f}" if n != "mean-speed" else "1, 1")
    rQ = (f"{paper_Q0[n] / paper_Q0['mean-speed']:.3f}, {m['Q0'] / b['Q0']:.3f}" if n != "mean-speed" else "1, 1")
    lines.append(f"| {labels[n]:<10} | {paper_I0[n]:<8.1f} | {m['I0']:<7.1f} | {m['I0'] / paper_I0[n]:<12.3f} | "
                 f"{paper_Q0[n]:<8.1f} | {m['Q0']:<7.1f} | {rI:<16} | {rQ:<16} |")
lines.append("")

# ISO 2631-1 comfort bands and tyre adhesion (issue 10, item 5): the paper's
# average road from the Table 3 run, and the same missions on the paper's
# "good" road and ISO 8608 class A (mission variants written here)
def road_variant(n, cls):
    path = os.path.join(tmp, f"{n}-{cls}.yaml")
    with open(mission[n]) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text.replace("road: {class: average}", f"road: {{class: {cls}}}").replace(f"name: {n}", f"name: {n}-{cls}"))
    return path


other = {}
for cls in ("good", "A"):
    args = ["analyze", vehicle, "-o", os.path.join(tmp, "road-" + cls)]
    for n in names:
        args += ["--mission", road_variant(n, cls)]
    subprocess.run([rc] + args, check=True, capture_output=True, text=True)
    with open(os.path.join(tmp, "road-" + cls, "results.json")) as f:
        other[cls] = {m["name"][: -len(cls) - 1]: m for m in json.load(f)["missions"]}
lines.append("Comfort (ISO 2631-1 Annex C band of `I`) and tyre adhesion index (rms dynamic over static load,")
lines.append("0-20 Hz) from the same runs; `I` also on the paper's \"good\" road and ISO 8608 class A:")
lines.append("")
lines.append("| mission    | I, average road (m/s²) | ISO 2631-1 band | adhesion front, rear | I good road (band) | I ISO A (band) | adhesion front, rear (good road) |")
lines.append("|------------|------:|-----------------|------------|------|------|------------|")
for n in names:
    m, g, a = idx[n], other["good"][n], other["A"][n]
    lines.append(f"| {labels[n]:<10} | {m['I']:.2f} | {m['comfort_band']} | "
                 f"{m['adhesion_index']['front']:.2f}, {m['adhesion_index']['rear']:.2f} | {g['I']:.2f} ({g['comfort_band']}) | {a['I']:.2f} ({a['comfort_band']}) | "
                 f"{g['adhesion_index']['front']:.2f}, {g['adhesion_index']['rear']:.2f} |")
lines.append("")

ref = main_road_I0()
cf = [main_road_I0("front.damping", v) for v in (500, 1000)]
cr = [main_road_I0("rear.damping", v) for v in (1000, 1800)]
kr_values = (10000, 12000, 14000, 16000, 18000, 20000)
kr = [main_road_I0("rear.stiffness", v) for v in kr_values]
kf10 = main_road_I0("front.stiffness", 10000)
kr_min = kr_values[kr.index(min(kr))]
sign = lambda ok: "yes" if ok else "**no**"
lines.append("Fig. 12 trends (main-road mission, I0 from `analyze` on `extends:` variants of the reference")
lines.append(f"scooter; reference I0 {ref:.1f}):")
lines.append("")
lines.append("| paper's trend | ours | holds |")
lines.append("|---------------|------|-------|")
lines.append(f"| I0 rises with front damping (500 → 1000 N s/m) | {cf[0]:.1f} → {cf[1]:.1f} | {sign(cf[1] > cf[0])} |")
lines.append(f"| depends more on front than on rear damping (rear 1000 → 1800 N s/m) | "
             f"front Δ {cf[1] - cf[0]:+.1f}, rear Δ {cr[1] - cr[0]:+.1f} | {sign(abs(cf[1] - cf[0]) > abs(cr[1] - cr[0]))} |")
lines.append(f"| interior minimum in rear stiffness (10-20 kN/m) | "
             f"{', '.join(f'{v / 1000:.0f}: {x:.1f}' for v, x in zip(kr_values, kr))}; minimum at {kr_min / 1000:.0f} kN/m | "
             f"{sign(kr_min not in (kr_values[0], kr_values[-1]))} |")
lines.append(f"| lower front stiffness lowers I0 (17.65 → 10 kN/m) | {ref:.1f} → {kf10:.1f} | {sign(kf10 < ref)} |")
table = "\n".join(lines) + "\n"

shutil.rmtree(tmp)
readme = os.path.join(src, "README.md")
with open(readme) as f:
    text = f.read()
begin, end = "<!-- paper-tables:begin -->\n", "<!-- paper-tables:end -->"
if begin not in text or end not in text:
    print("README.md has no paper-tables markers")
    sys.exit(1)
a = text.index(begin) + len(begin)
z = text.index(end)
if write:
    with open(readme, "w") as f:
        f.write(text[:a] + table + text[z:])
    print("README.md tables written")
    sys.exit(0)
if text[a:z] != table:
    sys.stdout.writelines(difflib.unified_diff(text[a:z].splitlines(True), table.splitlines(True), "README.md", "regenerated"))
    print("README.md differs from the tool's output: run tests/readme_tables.py build/src/cli/ridecomfort . --write")
    sys.exit(1)
print("README.md tables match the tool's output")
