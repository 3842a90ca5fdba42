#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The exported symbols of libridecomfort are exactly the functions declared
with RC_API in include/ridecomfort/*.h; every public header is C++-safe
(RC_BEGIN_DECLS ... RC_END_DECLS) and included by the umbrella header.

usage: check_api.py NM LIBRARY INCLUDE_DIR"""
import pathlib
import re
import subprocess
import sys


def strip(text):
    text = re.sub(r'/\*.*?\*/', ' ', text, flags=re.S)
    text = re.sub(r'//[^\n]*', ' ', text)
    text = re.sub(r'^\s*#[^\n]*(\\\n[^\n]*)*', ' ', text, flags=re.M)
    while True:  # drop struct/enum bodies
        t = re.sub(r'\{[^{}]*\}', ' ', text)
        if t == text:
            return text
        text = t


def declarations(header):
    """(name, has RC_API) of every function declared at file scope."""
    out = []
    for stmt in strip(header.read_text()).split(';'):
        stmt = ' '.join(stmt.split())
        if not stmt or stmt.startswith('typedef'):
            continue
        m = re.search(r'\b(rc_\w+)\s*\(', stmt)
        if m:
            out.append((m.group(1), re.search(r'\bRC_API\b', stmt[:m.start()]) is not None))
    return out


def main():
    nm, lib, inc = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
    res = subprocess.run([nm, '-D', '--defined-only', lib], check=True, capture_output=True, text=True)
    exported = set()
    for line in res.stdout.splitlines():
        f = line.split()
        if len(f) == 3 and f[1] in 'TWBDRVi':
            exported.add(f[2])
    problems = []
    declared = {}
    headers = sorted(inc.glob('*.h'))
    for h in headers:
        rel = f'include/ridecomfort/{h.name}'
        for name, has_api in declarations(h):
            declared[name] = rel
            if not has_api:
                problems.append(f'{rel}: {name} is declared without RC_API (write "RC_API" before its return type)')
            elif name not in exported:
                problems.append(f'{rel}: {name} is declared RC_API but the library does not define it')
        text = h.read_text()
        if h.name not in ('api.h', 'version.h', 'ridecomfort.h') and not (
                'RC_BEGIN_DECLS' in text and 'RC_END_DECLS' in text):
            problems.append(f'{rel}: no RC_BEGIN_DECLS/RC_END_DECLS (extern "C") around its declarations')
    for name in sorted(exported - set(declared)):
        problems.append(f'{lib}: {name} is exported but declared in no public header '
                        '(make it static, or keep it internal without RC_API)')
    umbrella = (inc / 'ridecomfort.h').read_text()
    for h in headers:
        if h.name != 'ridecomfort.h' and f'"ridecomfort/{h.name}"' not in umbrella:
            problems.append(f'include/ridecomfort/ridecomfort.h does not include ridecomfort/{h.name}')
    for p in problems:
        print(p, file=sys.stderr)
    # the expected counts come from the headers themselves
    print(f'{len(exported)} exported symbols, {len(declared)} declared functions in {len(headers)} headers')
    if not declared or not exported:
        print('nothing declared or exported: the check itself is broken', file=sys.stderr)
        return 1
    return 1 if problems else 0


sys.exit(main())
