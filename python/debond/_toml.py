# SPDX-License-Identifier: MIT
"""A scenario given as a dict, written as TOML text for the scenario parser.

The dict is the TOML tree of a scenario file: tables are dicts, arrays of
tables (``[[group]]``) are lists of dicts, quantities are strings with units
("1 um") or numbers in SI units.
"""
import math


def _key(k):
    k = str(k)
    if k and all(c.isalnum() or c in "_-" for c in k):
        return k
    return _string(k)


def _string(s):
    out = ['"']
    for c in s:
        if c == '"':
            out.append('\\"')
        elif c == "\\":
            out.append("\\\\")
        elif c == "\n":
            out.append("\\n")
        elif c == "\t":
            out.append("\\t")
        elif ord(c) < 0x20 or ord(c) == 0x7F:
            out.append("\\u%04x" % ord(c))
        else:
            out.append(c)
    out.append('"')
    return "".join(out)


def value(v):
    """One TOML value (inline form) for a Python value."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x) for x in v) + "]"
    if hasattr(v, "tolist"):  # a NumPy scalar or array
        return value(v.tolist())
    raise TypeError(f"a scenario value cannot be {type(v).__name__}: {v!r}")


def _is_table_array(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, dict) for x in v)


def dumps(tree):
    """TOML text of a dict of dicts (the tables as [sections])."""
    lines = []

    def table(d, path):
        scalars = [(k, v) for k, v in d.items()
                   if not isinstance(v, dict) and not _is_table_array(v)]
        for k, v in scalars:
            lines.append(f"{_key(k)} = {value(v)}")
        for k, v in d.items():
            sub = path + [_key(k)]
            if isinstance(v, dict):
                lines.append("")
                lines.append("[" + ".".join(sub) + "]")
                table(v, sub)
            elif _is_table_array(v):
                for item in v:
                    lines.append("")
                    lines.append("[[" + ".".join(sub) + "]]")
                    table(item, sub)

    if not isinstance(tree, dict):
        raise TypeError("a scenario is a dict of its TOML tables")
    table(tree, [])
    return "\n".join(lines) + "\n"
