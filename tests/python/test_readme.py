# SPDX-License-Identifier: MIT
"""The README's Python session runs as written, from the repository root,
and does what its comments say: a callback every 1000 steps, the run to the
scenario's stop, the particles as a view of the store, the history columns."""
import os
import re

import numpy as np


def test_the_readme_session_runs_as_written(root, capsys):
    text = (root / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1, "the README has one Python session"
    cwd = os.getcwd()
    os.chdir(root)
    try:
        scope = {}
        exec(compile(blocks[0], "README.md", "exec"), scope)
    finally:
        os.chdir(cwd)
    sim, pos, h = scope["sim"], scope["pos"], scope["h"]
    printed = capsys.readouterr().out.split("\n")
    steps = [int(line.split()[0]) for line in printed if line.strip()]
    assert steps and steps == list(range(1000, 1000 * len(steps) + 1, 1000))
    assert sim.step_count // 1000 == len(steps)
    assert abs(sim.displacement - 0.5e-6) < 0.01e-6   # the --set stop, 0.5 um
    assert pos.shape == (len(sim), 2) and np.shares_memory(pos, sim.pos)
    assert h["disp_m"][-1] == sim.displacement and len(h["disp_m"]) > 10
