#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
"""Checks that every project include points downwards in the layer table.

The table is the fenced ```layers block of DESIGN.md ("Architecture in a
page"), so that the drawing and this check cannot drift apart. Each line of the
block is one level, top first: the layer names before the ':' (the rest of the
line describes them). A file may include files of its own layer and of any
layer on a lower line, never a layer on its own line or above it.

A layer `x` is the folder src/x, or the top-level folder x where src/x does not
exist (app, scenes, bench, fuzz, tests, python). Every tracked .h/.cpp under src/,
app/, scenes/, bench/, fuzz/, tests/ and python/ is scanned for #include "...". An
include `x/...` belongs to layer x; an include without a folder names a file
beside the includer (its own layer) or a header generated at build time (not
part of any layer, skipped).

Usage: check_layers.py [SOURCE_DIR]. Exit 0: every include points downwards;
1: a violation (each printed as file:line, the include and the two layers);
2: the table or the tree cannot be read.
"""

import os
import re
import subprocess
import sys

SCANNED = ("src", "app", "scenes", "bench", "fuzz", "tests", "python")
EXTENSIONS = (".h", ".cpp")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
NAME = re.compile(r"^[a-z][a-z0-9_]*$")


def fail(message):
    print(f"check_layers: {message}", file=sys.stderr)
    sys.exit(2)


def read_table(design):
    """Returns {layer: (level, line)}, level 0 = top, from DESIGN.md."""
    try:
        with open(design, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        fail(f"cannot read {design}: {e.strerror}")
    starts = [n for n, text in enumerate(lines) if text.strip() == "```layers"]
    if len(starts) != 1:
        fail(f"{design}: expected one ```layers block, found {len(starts)}")
    table = {}
    level = 0
    for n in range(starts[0] + 1, len(lines)):
        text = lines[n]
        if text.strip() == "```":
            break
        if not text.strip():
            continue
        names = text.split(":", 1)[0].split()
        if not names:
            fail(f"{design}:{n + 1}: a level without layer names")
        for name in names:
            if not NAME.match(name):
                fail(f"{design}:{n + 1}: '{name}' is not a layer name")
            if name in table:
                fail(f"{design}:{n + 1}: layer '{name}' is already on line {table[name][1]}")
            table[name] = (level, n + 1)
        level += 1
    else:
        fail(f"{design}:{starts[0] + 1}: the ```layers block is not closed")
    if not table:
        fail(f"{design}:{starts[0] + 1}: the ```layers block is empty")
    return table


def tracked_files(root):
    """Paths (relative, with '/') of the scanned C++ files."""
    paths = None
    if os.path.exists(os.path.join(root, ".git")):
        try:
            out = subprocess.run(["git", "-C", root, "ls-files", "-z", "--", *SCANNED],
                                 capture_output=True, check=True).stdout
            paths = [p for p in out.decode().split("\0") if p]
        except (OSError, subprocess.CalledProcessError):
            paths = None
    if paths is None:
        # Not a git checkout (an unpacked archive): every file on disk.
        paths = []
        for top in SCANNED:
            for folder, _, files in os.walk(os.path.join(root, top)):
                rel = os.path.relpath(folder, root).replace(os.sep, "/")
                paths += [f"{rel}/{name}" for name in files]
    return sorted(p for p in paths if p.endswith(EXTENSIONS)
                  and os.path.isfile(os.path.join(root, p)))


def layer_of_file(path, table, root):
    """The layer a file under SCANNED belongs to, or None."""
    parts = path.split("/")
    if parts[0] == "src":
        name = parts[1] if len(parts) > 2 else None
        return name if name in table else None
    name = parts[0]
    # A top-level folder is a layer only where src/ has no folder of that name.
    if name in table and not os.path.isdir(os.path.join(root, "src", name)):
        return name
    return None


def layer_of_include(include, table, root):
    """The layer an include `x/...` names, or None where x is no layer."""
    name = include.split("/", 1)[0]
    if name not in table:
        return None
    if os.path.isdir(os.path.join(root, "src", name)) or os.path.isdir(os.path.join(root, name)):
        return name
    return None


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), "..", ".."))
    design = os.path.join(root, "DESIGN.md")
    table = read_table(design)
    files = tracked_files(root)
    if not files:
        fail(f"no C++ files found under {root}")
    problems = []
    for path in files:
        own = layer_of_file(path, table, root)
        if own is None:
            problems.append(f"{path}: its folder is no layer of the ```layers block in DESIGN.md")
            continue
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            for number, text in enumerate(f, start=1):
                m = INCLUDE.match(text)
                if not m:
                    continue
                include = m.group(1)
                if "/" not in include:
                    continue  # beside the includer, or generated at build time
                target = layer_of_include(include, table, root)
                if target is None:
                    problems.append(f"{path}:{number}: #include \"{include}\": "
                                    f"'{include.split('/', 1)[0]}' is no layer of DESIGN.md")
                    continue
                if target == own:
                    continue
                mine, theirs = table[own][0], table[target][0]
                if theirs <= mine:
                    where = "on its own line" if theirs == mine else "above it"
                    problems.append(f"{path}:{number}: #include \"{include}\": layer '{own}' "
                                    f"(DESIGN.md:{table[own][1]}) includes layer '{target}' "
                                    f"(DESIGN.md:{table[target][1]}), {where}")
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} include(s) against the layers of DESIGN.md")
        return 1
    print(f"check_layers: {len(files)} files, {len(table)} layers, every include points downwards")
    return 0


if __name__ == "__main__":
    sys.exit(main())
