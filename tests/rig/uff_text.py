# SPDX-License-Identifier: GPL-3.0-or-later
"""Datasets of an ASCII UFF file, for the rig tests' scripts."""


def datasets(text):
    """The datasets of an ASCII UFF text: lists of lines between -1 lines (number line first)."""
    out, cur = [], None
    for line in text.split("\n"):
        if line.strip() == "-1":
            if cur is None:
                cur = []
            else:
                out.append(cur)
                cur = None
        elif cur is not None:
            cur.append(line)
    return out
