#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
"""Runs check_layers.py on small trees written here and checks its verdicts.

Usage: test_check_layers.py CHECK_LAYERS_PY. Exit 0 when every case gives the
expected exit code and message, 1 otherwise.
"""

import os
import subprocess
import sys
import tempfile

DESIGN = """# design

```layers
app        : top
world      : middle
bonds laws : siblings
core       : bottom
```
"""


def tree(root, files, design=DESIGN):
    with open(os.path.join(root, "DESIGN.md"), "w", encoding="utf-8") as f:
        f.write(design)
    for path, text in files.items():
        os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
        with open(os.path.join(root, path), "w", encoding="utf-8") as f:
            f.write(text)


def run(script, files, design=DESIGN):
    with tempfile.TemporaryDirectory() as root:
        tree(root, files, design)
        p = subprocess.run([sys.executable, script, root], capture_output=True, text=True)
        return p.returncode, p.stdout + p.stderr


BASE = {
    "src/core/vec.h": "#pragma once\n#include <cmath>\n",
    "src/laws/law.h": '#include "core/vec.h"\n',
    "src/bonds/store.h": '#include "core/vec.h"\n#include "bonds/other.h"\n',
    "src/bonds/other.h": "",
    "src/world/world.h": '#include "bonds/store.h"\n#include "laws/law.h"\n#include "gen.h"\n',
    "app/main.cpp": '#include "world/world.h"\n#include "core/vec.h"\n',
}


def main():
    script = sys.argv[1]
    cases = [
        ("every include downwards", {}, None, 0, ["every include points downwards"]),
        ("upward include",
         {"src/bonds/store.h": '#include "core/vec.h"\n\n #  include "world/world.h"\n'}, None, 1,
         ["src/bonds/store.h:3: #include \"world/world.h\"", "layer 'bonds'", "layer 'world'",
          "above it"]),
        ("include of a sibling", {"src/laws/law.h": '#include "bonds/store.h"\n'}, None, 1,
         ["src/laws/law.h:1: #include \"bonds/store.h\"", "layer 'laws'", "layer 'bonds'",
          "on its own line"]),
        ("include of the top from below", {"src/core/vec.h": '#include "app/main.h"\n'}, None, 1,
         ["src/core/vec.h:1:", "layer 'core'", "layer 'app'", "above it"]),
        ("folder that is no layer", {"src/extra/x.h": '#include "core/vec.h"\n'}, None, 1,
         ["src/extra/x.h: its folder is no layer"]),
        ("include of an unknown folder", {"src/world/w.cpp": '#include "nowhere/x.h"\n'}, None, 1,
         ["src/world/w.cpp:1: #include \"nowhere/x.h\"", "no layer"]),
        ("no layer table", {}, "# design\n", 2, ["expected one ```layers block"]),
        ("layer listed twice", {}, DESIGN.replace("core       :", "core laws  :"), 2,
         ["layer 'laws' is already on line"]),
    ]
    failures = 0
    for name, changes, design, want_rc, want_text in cases:
        files = dict(BASE)
        files.update(changes)
        rc, out = run(script, files, design if design is not None else DESIGN)
        missing = [t for t in want_text if t not in out]
        if rc != want_rc or missing:
            failures += 1
            print(f"FAIL {name}: exit {rc} (want {want_rc}), missing {missing}\n{out}")
        else:
            print(f"ok   {name}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
