#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes fitted values into a vehicle file in place, keeping its layout and
# comments: reads the `path=value` lines that `fit_scooter fit|search` prints
# (values to 4 significant digits) from standard input and replaces each
# key's number in VEHICLE.yaml (block mappings, inline {..} mappings and
# [x, z] lists; `key[i]` is element i of a list).
# Usage: fit_scooter fit ... | set_values.py VEHICLE.yaml
import re, sys

path = sys.argv[1]
values = {}
for line in sys.stdin:
    m = re.match(r"^([A-Za-z_.\[\]0-9]+)=(\S+)", line)
    if m:
        v = m.group(2)
        if "e+" in v:  # %.4g of a large value: written out (1.235e+05 -> 123500)
            v = str(int(round(float(v))))
        values[m.group(1)] = v

lines = open(path).read().split("\n")
done = set()
stack = []  # (indent, key) of the enclosing block mappings
num = r"-?[0-9][0-9.eE+-]*"
for n, line in enumerate(lines):
    body = line.split("#", 1)[0]
    m = re.match(r"^( *)([A-Za-z_]+):(.*)$", body)
    if not m:
        continue
    indent, key, rest = len(m.group(1)), m.group(2), m.group(3)
    while stack and stack[-1][0] >= indent:
        stack.pop()
    prefix = ".".join(k for _, k in stack + [(indent, key)])
    if rest.strip() == "":
        stack.append((indent, key))
        continue
    new = line
    if rest.strip().startswith("{"):  # inline mapping: key: {a: 1, b: 2}
        for sub in re.findall(r"([A-Za-z_]+):", rest):
            full = prefix + "." + sub
            if full in values:
                new = re.sub(r"(\b" + sub + r": *)(" + num + ")", lambda q: q.group(1) + values[full], new, count=1)
                done.add(full)
            for i in (0, 1):
                if f"{full}[{i}]" in values:
                    lst = re.search(r"\b" + sub + r": *\[(" + num + r"), *(" + num + r")\]", new)
                    parts = [lst.group(1), lst.group(2)]
                    parts[i] = values[f"{full}[{i}]"]
                    new = new[:lst.start(1)] + parts[0] + ", " + parts[1] + new[lst.end(2):]
                    done.add(f"{full}[{i}]")
    elif rest.strip().startswith("["):  # key: [x, z]
        lst = re.search(r"\[(" + num + r"), *(" + num + r")\]", line)
        parts = [lst.group(1), lst.group(2)]
        for i in (0, 1):
            if f"{prefix}[{i}]" in values:
                parts[i] = values[f"{prefix}[{i}]"]
                done.add(f"{prefix}[{i}]")
        new = line[:lst.start(1)] + parts[0] + ", " + parts[1] + line[lst.end(2):]
    elif prefix in values:  # key: number
        new = re.sub(r"(" + key + r": *)(" + num + ")", lambda q: q.group(1) + values[prefix], line, count=1)
        done.add(prefix)
    lines[n] = new

missing = sorted(set(values) - done)
if missing:
    sys.exit(f"{path}: not found: {', '.join(missing)}")
open(path, "w").write("\n".join(lines))
print(f"{path}: {len(done)} values written")
