#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fails when a function in src/ is longer than LIMIT (80) lines (issue 8:
functions over ~80 lines are split where a name explains a step); the meson
test `function-length` runs it.

A function's length is the number of lines from its opening brace to its closing
brace, both included (the signature is not counted). The scanner blanks comments,
string and character literals and preprocessor lines (keeping the newlines), then
matches braces: a brace at file level that follows `)` opens a function body
(struct, union, enum and initialiser braces follow a name or `=`). It does not
parse C; it is right for this tree's code, which formats every function as
`type name(args)\\n{ ... }`. `--list N` prints every function over N lines.

Usage: check_function_length.py SOURCE_ROOT [--list N]
"""
import os
import re
import sys

LIMIT = 80
# Functions allowed to exceed LIMIT, each with the reason it stays whole.
# Keep this list short and justified; an entry that no longer exceeds the
# limit (or no longer exists) is an error, so the list cannot go stale.
ALLOW = {
}


def blank(text):
    """Comments, literals and preprocessor lines replaced by spaces, newlines kept."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in ' \t':
            out.append(c)
            i += 1
            continue
        if line_start and c == '#':
            # a directive, with its backslash continuations
            while i < n and text[i] != '\n':
                if text[i] == '\\' and i + 1 < n and text[i + 1] == '\n':
                    out.append(' \n')
                    i += 2
                    continue
                out.append(' ')
                i += 1
            continue
        line_start = False
        if text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
            continue
        if text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            out.append(' ' * (j - i))
            i = j
            continue
        if c in '"\'':
            j = i + 1
            while j < n and text[j] != c and text[j] != '\n':
                j += 2 if text[j] == '\\' else 1
            j = min(j + 1, n)
            out.append(c + re.sub(r'[^\n]', ' ', text[i + 1:j - 1]) + c)
            i = j
            continue
        if c == '\n':
            line_start = True
        out.append(c)
        i += 1
    return ''.join(out)


def functions(path):
    """(name, first line, length) of every function defined in the file."""
    with open(path, encoding='utf-8') as f:
        text = blank(f.read())
    found = []
    depth = 0
    start = None
    for m in re.finditer(r'[{}]', text):
        if m.group() == '{':
            if depth == 0:
                before = text[:m.start()].rstrip()
                if before.endswith(')'):
                    # the name before the matching '('
                    k, par = len(before) - 1, 0
                    while k >= 0:
                        par += {')': 1, '(': -1}.get(before[k], 0)
                        if par == 0:
                            break
                        k -= 1
                    name = re.search(r'(\w+)\s*$', before[:k])
                    start = (name.group(1) if name else '?', text.count('\n', 0, m.start()) + 1)
                else:
                    start = None
            depth += 1
        else:
            depth -= 1
            if depth == 0 and start:
                end = text.count('\n', 0, m.start()) + 1
                found.append((start[0], start[1], end - start[1] + 1))
                start = None
    return found


def main():
    root = sys.argv[1]
    limit = int(sys.argv[3]) if len(sys.argv) > 3 and sys.argv[2] == '--list' else LIMIT
    over, seen = [], {}
    for d, _, files in sorted(os.walk(os.path.join(root, 'src'))):
        for fn in sorted(files):
            if not fn.endswith('.c'):
                continue
            path = os.path.join(d, fn)
            rel = os.path.relpath(path, root)
            for name, line, length in functions(path):
                key = f'{rel}:{name}'
                seen[key] = length
                if length > limit:
                    over.append((length, rel, line, name))
    status = 0
    for length, rel, line, name in sorted(over, reverse=True):
        key = f'{rel}:{name}'
        if limit == LIMIT and key in ALLOW:
            continue
        print(f'{rel}:{line}: {name}: {length} lines (limit {limit})')
        status = 1
    for key in ALLOW:
        if key not in seen:
            print(f'allow-list entry {key}: no such function')
            status = 1
        elif seen[key] <= LIMIT:
            print(f'allow-list entry {key}: {seen[key]} lines, within the limit: remove it')
            status = 1
    n = len(seen)
    print(f'{n} functions in src/, {len(over)} over {limit} lines' +
          (f' ({len([1 for o in over if f"{o[1]}:{o[3]}" in ALLOW])} allowed)' if limit == LIMIT else ''))
    return status


if __name__ == '__main__':
    sys.exit(main())
