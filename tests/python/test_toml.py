# SPDX-License-Identifier: MIT
"""A scenario dict written as TOML reads back as the same tree."""
import math
import tomllib

import pytest

import debond


def test_a_tree_round_trips():
    tree = {
        "name": 'quote " and \\ backslash',
        "include": ["a.toml", "b.toml"],
        "world": {"thickness": 1, "gravity": [0, -9.81], "damping": {"local": 0.7}},
        "material": [{"name": "epoxy", "density": "1200 kg/m^3", "friction": 0.5}],
        "specimen": {"region": {"shape": "union", "parts": [
            {"shape": "rectangle", "min": [0, 0], "max": ["40 um", "20 um"]}]}},
        "bonds": {"gap_tolerance": "0.1 um", "rule": [{"groups": ["m", "m"], "model": "x"},
                                                       {"groups": ["*", "*"], "model": "y"}]},
        "output": {"contact_network": False, "picture_at": [1e-6, 2.5e-6]},
        "weird key": {"tab\there": "line\nbreak"},
    }
    assert tomllib.loads(debond.toml(tree)) == tree


def test_special_floats_and_bad_values():
    back = tomllib.loads(debond.toml({"a": math.inf, "b": -math.inf}))
    assert back == {"a": math.inf, "b": -math.inf}
    assert math.isnan(tomllib.loads(debond.toml({"c": math.nan}))["c"])
    with pytest.raises(TypeError):
        debond.toml({"x": object()})
