#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fails when a tracked source, script or build file lacks the licence line
`SPDX-License-Identifier: GPL-3.0-or-later` within its first HEAD (3) lines
(after a shebang, after the scdoc preamble line of a man page); the meson test
`spdx` runs it.

Which files must carry it: C/C++ sources and headers, Python and shell scripts,
every file that starts with `#!` (e.g. .ci/run), meson.build and
meson_options.txt, the report templates (templates/*.yaml), the valgrind and
LeakSanitizer suppressions, linker version scripts (*.map), the man page
sources (*.scd) and the JSON Schema (its "$comment"). Not checked: input data
(vehicles/, tests/data/, tests/fit/*.yaml, fuzz seeds: the files the tool
reads, not code), documentation (*.md, LICENSE), .gitignore, and .ci/packages
(a bare list of package names the README's one-line install passes to
apt-get through `$(cat .ci/packages)`, where a comment would break it).

The file list is `git ls-files` in a git checkout, else every file under the
root (a release tarball), build directories and .git left out.
`--self-test` runs the check on a temporary tree with one file lacking the line
and one carrying it, and fails unless exactly the first is reported.

Usage: check_spdx.py SOURCE_ROOT | --self-test
"""
import os
import subprocess
import sys
import tempfile

LINE = "SPDX-License-Identifier: GPL-3.0-or-later"
HEAD = 3
SUFFIXES = (".c", ".h", ".cpp", ".py", ".sh", ".supp", ".map", ".scd", ".schema.json")
NAMES = ("meson.build", "meson_options.txt")
DATA_DIRS = ("vehicles/", "tests/data/", "tests/fit/", "tests/fuzz/seeds/", "tests/fuzz/corpus/")


def tracked(root):
    """Paths relative to root: git's list, or a walk when root is no checkout."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, check=True)
        files = [f for f in out.stdout.decode().split("\0") if f]
        if files:
            return files
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for d, dirs, names in os.walk(root):
        dirs[:] = [x for x in dirs if x != ".git" and not x.startswith("build")]
        files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    return files


def first_lines(path):
    try:
        with open(path, "rb") as f:
            return [f.readline() for _ in range(HEAD)]
    except OSError:
        return []


def must_carry(rel, path):
    name = os.path.basename(rel)
    if rel.startswith("templates/") and name.endswith(".yaml"):
        return True
    if rel.startswith(DATA_DIRS) and not name.endswith(SUFFIXES + NAMES):
        return False
    if name.endswith(SUFFIXES) or name in NAMES:
        return True
    lines = first_lines(path)
    return bool(lines) and lines[0].startswith(b"#!")


def missing(root):
    bad = []
    for rel in sorted(tracked(root)):
        path = os.path.join(root, rel)
        if not os.path.isfile(path) or not must_carry(rel, path):
            continue
        if not any(LINE.encode() in l for l in first_lines(path)):
            bad.append(rel)
    return bad


def self_test():
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "tests"))
        with open(os.path.join(d, "tests", "without.sh"), "w") as f:
            f.write("#!/bin/sh\necho no licence line\n")
        with open(os.path.join(d, "tests", "with.sh"), "w") as f:
            f.write("#!/bin/sh\n# " + LINE + "\n")
        with open(os.path.join(d, "meson.build"), "w") as f:
            f.write("project('x', 'c')\n")
        with open(os.path.join(d, "notes.md"), "w") as f:
            f.write("documentation, not checked\n")
        got = missing(d)
    want = ["meson.build", "tests/without.sh"]
    if got != want:
        print(f"self-test: reported {got}, expected {want}")
        return 1
    print("self-test: the two files without the line reported, the others not")
    return 0


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-1])
        return 2
    if sys.argv[1] == "--self-test":
        return self_test()
    bad = missing(sys.argv[1])
    for rel in bad:
        print(f"{rel}: no '{LINE}' in its first {HEAD} lines")
    print(f"{len(bad)} file(s) without the licence line")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
