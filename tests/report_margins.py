#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every word of the design-review report, the summary report and a comparison
sheet lies inside the page's text block: no table cell runs past the right
margin into its neighbour or off the page (a ISO comfort reaction such as
"very uncomfortable / extremely uncomfortable" once did).

Word boxes come from poppler's `pdftotext -bbox` (independent of our layout
code). The text block is the layout's: A4 (595.28 x 841.89 pt) with 60 pt
margins (src/output/layout.c); tolerance 1 pt for glyph side bearings."""
import os, re, subprocess, sys, tempfile

exe, src = sys.argv[1], sys.argv[2]
MARGIN, TOL = 60.0, 1.0
WORD = re.compile(r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">([^<]*)</word>')
PAGE = re.compile(r'<page width="([\d.]+)" height="([\d.]+)">')


def overlap(a, b):
    """Depth (pt) by which two word boxes overlap in both directions, 0 if apart."""
    dx = min(a[2], b[2]) - max(a[0], b[0])
    dy = min(a[3], b[3]) - max(a[1], b[1])
    return min(dx, dy) if dx > 0 and dy > 0 else 0.0


def words_outside(pdf):
    html = subprocess.run(["pdftotext", "-bbox", pdf, "-"], check=True, capture_output=True, text=True).stdout
    bad = []
    for n, page in enumerate(html.split("<page ")[1:], 1):
        pw = float(PAGE.match("<page " + page).group(1))
        words = [(float(a), float(b), float(c), float(d), w) for a, b, c, d, w in WORD.findall(page)]
        for x0, y0, x1, y1, w in words:
            if x0 < MARGIN - TOL or x1 > pw - MARGIN + TOL:
                bad.append(f"page {n}: '{w}' spans x = {x0:.1f}..{x1:.1f} pt "
                           f"(text block {MARGIN:.0f}..{pw - MARGIN:.0f})")
        # two words drawn over each other (a title running into its neighbour's);
        # poppler's boxes include the line gap, hence the 1.5 pt allowance
        for i, a in enumerate(words):
            for b in words[i + 1:]:
                if overlap(a, b) > 1.5:
                    bad.append(f"page {n}: '{a[4]}' and '{b[4]}' overlap at x = {a[0]:.1f}, y = {a[1]:.1f} pt")
    return bad


def run(args):
    r = subprocess.run([exe] + args + ["-q"], capture_output=True, text=True)
    if r.returncode not in (0, 4):  # compare: 4 = a threshold failed, files written
        sys.exit(f"{' '.join(args)}: exit {r.returncode}\n{r.stderr}")


fails = []
with tempfile.TemporaryDirectory() as tmp:
    veh = os.path.join(src, "vehicles", "scooter150.yaml")
    jobs = [
        (["report", veh, "--no-animations", "-o", f"{tmp}/dr"], f"{tmp}/dr/report.pdf"),
        (["report", veh, "--template", os.path.join(src, "templates", "summary.yaml"), "-o", f"{tmp}/su"],
         f"{tmp}/su/report.pdf"),
        (["compare", veh, os.path.join(src, "vehicles", "scooter150-soft-front.yaml"),
          os.path.join(src, "vehicles", "scooter150-2025.yaml"),
          "--thresholds", os.path.join(src, "vehicles", "thresholds.yaml"), "-o", f"{tmp}/cmp"],
         f"{tmp}/cmp/comparison.pdf"),
    ]
    for args, pdf in jobs:
        run(args)
        fails += [f"{os.path.basename(pdf)} ({args[0]}): {b}" for b in words_outside(pdf)]
for f in fails:
    print(f)
print(f"{len(fails)} words outside the text block")
sys.exit(1 if fails else 0)
