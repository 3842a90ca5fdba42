#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Binary UFF 58b against ASCII 58. Every hand-written ASCII file of
# tests/data/rig (one per header variant the reader accepts) is rewritten
# here as binary 58b (ID line "    58b" + byte ordering, floating point format
# 2 = IEEE 754, 11 ASCII lines, byte count; records 1-11 unchanged; record 12
# as packed floats, the closing -1 right after them), little and big endian,
# in the file's own precision and all in double; both files must read the
# same (tests/rig/rig_dump prints what the reader stored, %.17g). Malformed
# binary files built from them must be refused with the line and column this
# script computes from the bytes it wrote. End to end: analyze --frf on a
# binary copy of a synthetic test gives the ASCII run's indices, byte for byte.
# Usage: check_uff58b.py RIDECOMFORT RIG_DUMP RIG_SYNTH SOURCE_DIR
from uff_text import datasets
import os, re, shutil, struct, subprocess, sys, tempfile

rc, dump, synth, src = sys.argv[1:5]
data = os.path.join(src, "tests/data/rig")
tmp = tempfile.mkdtemp()
failures = 0


def fail(msg):
    global failures
    failures += 1
    print("FAIL " + msg)




def binary58(ds, endian, double=False, newline=False, fp=2, nbytes=None, tweak=None):
    """Dataset 58 lines as 58b bytes; the other datasets as they are. Returns (bytes, offset of record 12)."""
    if ds[0].strip() != "58":
        return ("    -1\n" + "\n".join(ds) + "\n    -1\n").encode(), None
    rec = list(ds[1:12])
    dtype = int(rec[6].split()[0])
    if double:
        dtype = {2: 4, 5: 6}.get(dtype, dtype)
        rec[6] = "%10d" % dtype + rec[6][10:]
    vals = [float(x.replace("D", "E")) for line in ds[12:] for x in line.split()]
    if tweak:
        tweak(vals)
    packed = struct.pack(("<" if endian == 1 else ">") + ("f" if dtype in (2, 5) else "d") * len(vals), *vals)
    n = len(packed) if nbytes is None else nbytes
    head = ("%6d\n%6db%6d%6d%12d%12d%6d%6d%12d%12d\n" % (-1, 58, endian, fp, 11, n, 0, 0, 0, 0)
            + "\n".join(rec) + "\n").encode()
    return head + packed + (b"\n" if newline else b"") + b"    -1\n", len(head)


def write_variant(stem, name, **kw):
    """tmp/<name>.uff from tests/data/rig/<stem>.uff and its description; the offsets of each record 12."""
    text = open(os.path.join(data, stem + ".uff")).read()
    blob, offsets = b"", []
    for ds in datasets(text):
        b, off = binary58(ds, **kw)
        if off is not None:
            offsets.append(len(blob) + off)
        blob += b
    open(os.path.join(tmp, name + ".uff"), "wb").write(blob)
    desc = open(os.path.join(data, stem + ".yaml")).read()
    desc = re.sub(r"(?m)^data: .*$", "data: %s.uff" % name, desc)
    open(os.path.join(tmp, name + ".yaml"), "w").write(desc)
    return os.path.join(tmp, name + ".yaml"), blob, offsets


def run_dump(yaml_path, code=0):
    p = subprocess.run([dump, yaml_path], capture_output=True, text=True)
    if p.returncode != code:
        fail(f"rig_dump {yaml_path}: exit {p.returncode}, expected {code}\n{p.stderr}")
    return p


def table(out):
    lines = out.strip().split("\n")
    return lines[:2], [[float(x) for x in l.split()] for l in lines[2:]]


def agree(name, got, want, rtol):
    """Every frequency and complex FRF within rtol (relative to |H|), coherences likewise."""
    (gh, gv), (wh, wv) = table(got), table(want)
    if gh != wh or len(gv) != len(wv):
        fail(f"{name}: {gh} {len(gv)} rows, ASCII {wh} {len(wv)} rows")
        return
    worst = 0.0
    for g, w in zip(gv, wv):
        if abs(g[0] - w[0]) > rtol * abs(w[0]):
            fail(f"{name}: frequency {g[0]!r} against {w[0]!r}")
        for k in range(1, len(w), 3):
            h, hw = complex(g[k], g[k + 1]), complex(w[k], w[k + 1])
            err = abs(h - hw) / abs(hw) if hw else abs(h)
            worst = max(worst, err, abs(g[k + 2] - w[k + 2]))
    if not worst <= rtol:
        fail(f"{name}: binary and ASCII readings differ by {worst:.3g} (relative), allowed {rtol:g}")
    print(f"{name}: agree within {worst:.3g} (allowed {rtol:g})")


# 1. Every header variant: binary equals ASCII. All in double precision the
# values are the ASCII ones packed to the bit: exact. In the file's own
# precision the single-precision datasets (types 2, 5) pass through a 4-byte
# float, whose 24-bit significand rounds each value by at most 2^-24 = 6.0e-8
# relative; a phase in degrees (magnitude_phase) up to 150 deg = 2.6 rad turns
# that into 1.6e-7 of |H|, and a velocity or transmissibility conversion
# multiplies the abscissa's rounding by its power of i w (at most 2): 4e-7 is
# allowed.
stems = ["single-even", "double-uneven", "magphase-transmissibility", "velocity-coherence", "general-type-labels", "units164",
         "coherence-type"]
for stem in stems:
    want = run_dump(os.path.join(data, stem + ".yaml")).stdout
    for endian in (1, 2):
        for double in (False, True):
            for newline in (False, True):
                name = f"{stem}-{'le' if endian == 1 else 'be'}{'-double' if double else ''}{'-nl' if newline else ''}"
                y, _, _ = write_variant(stem, name, endian=endian, double=double, newline=newline)
                p = run_dump(y)
                if not p.returncode:
                    agree(name, p.stdout, want, 0 if double else 4e-7)


# 2. Malformed binary files: refused (exit 2) with the line and column of the
# fault, counted here from the bytes written (every newline byte counts).
def where(blob, pos):
    line = blob[:pos].count(b"\n") + 1
    return line, pos - (blob.rfind(b"\n", 0, pos) + 1) + 1


def refused(name, blob, needle_fmt, pos=None, line=None):
    path = os.path.join(tmp, name + ".uff")
    open(path, "wb").write(blob)
    desc = re.sub(r"(?m)^data: .*$", "data: %s.uff" % name, open(os.path.join(data, "single-even.yaml")).read())
    yp = os.path.join(tmp, name + ".yaml")
    open(yp, "w").write(desc)
    p = run_dump(yp, 2)
    if pos is not None:
        l, c = where(blob, pos)
        mark = f"{name}.uff:{l}:{c}: error: "
    else:
        mark = f"{name}.uff:{line}:1: error: "
    if mark + needle_fmt not in p.stderr:
        fail(f"{name}: stderr lacks '{mark + needle_fmt}':\n{p.stderr}")


_, good, offs = write_variant("single-even", "base", endian=1)
second = good.index(b"    -1\n    58b", 10)           # the ID of the second dataset
id2_line = good[:second].count(b"\n") + 2
# truncated in the middle of the second dataset's binary record 12
cut = offs[1] + 17
refused("truncated-binary", good[:cut],
        f"UFF 58b record 12: expected 40 bytes of binary data, found 17 before the end of the file (truncated)", pos=offs[1])
# byte count of the ID line not that of record 7 (5 complex single points: 40 bytes)
ds = datasets(open(os.path.join(data, "single-even.uff")).read())
blob = b"".join(binary58(d, 1, nbytes=36)[0] for d in ds)
refused("byte-count", blob, "UFF 58b ID line: expected 40 bytes of data (record 7, line 9: 5 points x 2 values x 4 bytes), found 36",
        line=2)
# DEC VMS floats, an unknown byte ordering, other than 11 ASCII lines
refused("dec-vms", b"".join(binary58(d, 2, fp=1)[0] for d in ds),
        "UFF 58b ID line: expected floating point format 2 (IEEE 754), found 1 (DEC VMS floats are not read", line=2)
blob = b"".join(binary58(d, 1)[0] for d in ds).replace(b"    58b     1", b"    58b     3", 1)
refused("byte-order", blob, "UFF 58b ID line: expected byte ordering 1 (little endian) or 2 (big endian), found 3", line=2)
blob = b"".join(binary58(d, 1)[0] for d in ds).replace(b"          11          40", b"          12          40", 1)
refused("ascii-lines", blob, "UFF 58b ID line: expected 11 ASCII lines (records 1 to 11) before the binary data, found 12",
        line=2)
# more bytes than the ID line says: the closing -1 is not right after them
blob = good[:offs[1] + 40] + b"\x00\x00\x00\x00" + good[offs[1] + 40:]
refused("no-closing", blob, "UFF 58b: expected the closing -1 right after the 40 bytes of record 12, found '????", pos=offs[1] + 40)
# a NaN among the values (the third value of the first dataset)
blob = b"".join(binary58(d, 2, tweak=lambda v: v.__setitem__(2, float("nan")))[0] for d in ds[:1]) + good[second:]
refused("nan", blob, "UFF 58b record 12: expected a finite number, found nan", pos=offs[0] + 8)
# a non-increasing uneven abscissa (double precision, 3 values a point: the 4th point's frequency)
du = datasets(open(os.path.join(data, "double-uneven.uff")).read())
blob = b"".join(binary58(d, 1, tweak=lambda v: v.__setitem__(9, 1.5))[0] for d in du[:1])
refused("non-monotone", blob, "UFF 58b record 12: expected increasing frequencies, found 1.5 Hz after 2 Hz",
        pos=binary58(du[0], 1)[1] + 9 * 8)

# 3. End to end: a synthetic rig test (complex double FRFs, real double
# coherences) in binary gives the indices of its ASCII form exactly.
base = os.path.join(tmp, "synth")
subprocess.run([synth, os.path.join(src, "tests/data/rig/scooter150-perturbed.yaml"), base], check=True)
text = open(base + ".uff").read()
blob = b"".join(binary58(d, 2)[0] for d in datasets(text))
open(base + "-b.uff", "wb").write(blob)
desc = open(base + ".yaml").read().replace("data: synth.uff", "data: synth-b.uff")
open(base + "-b.yaml", "w").write(desc)
missions = ["--mission", os.path.join(src, "vehicles/missions/uniform.yaml"),
            "--mission", os.path.join(src, "vehicles/missions/urban.yaml")]
outs = []
for y in (base + ".yaml", base + "-b.yaml"):
    out = y[:-5] + "-out"
    p = subprocess.run([rc, "analyze", "--frf", y, *missions, "-o", out], capture_output=True, text=True)
    if p.returncode:
        fail(f"analyze --frf {y}: exit {p.returncode}\n{p.stderr}")
    outs.append(out)
if all(os.path.exists(os.path.join(o, "indices.csv")) for o in outs):
    a, b = (open(os.path.join(o, "indices.csv"), "rb").read() for o in outs)
    if a != b:
        fail("analyze --frf: the binary test's indices.csv differs from the ASCII test's")
    print(f"analyze --frf binary 58b (big endian, double) = ASCII: indices.csv identical ({len(a)} bytes)")
# malformed binary through the CLI: exit 2, nothing written
shutil.copy(os.path.join(tmp, "truncated-binary.uff"), base + "-t.uff")
open(base + "-t.yaml", "w").write(open(os.path.join(tmp, "truncated-binary.yaml")).read().replace("truncated-binary.uff", "synth-t.uff"))
out = os.path.join(tmp, "refused")
p = subprocess.run([rc, "analyze", "--frf", base + "-t.yaml", *missions, "-o", out], capture_output=True, text=True)
if p.returncode != 2 or os.path.exists(out) or "(truncated)" not in p.stderr:
    fail(f"analyze --frf on a truncated 58b: exit {p.returncode}, {p.stderr}")

shutil.rmtree(tmp, ignore_errors=True)
if failures:
    print(f"{failures} failure(s)")
    sys.exit(1)
print("uff58b checks passed")
