#!/usr/bin/env python3
"""Edit the run-state text at the end of a debond world file and recompute
its FNV-1a checksum, so that only the content checks of `debond resume` can
refuse the edit. Usage: edit_checkpoint.py FILE PYTHON-EXPRESSION, where the
expression maps the list of text lines `lines` to a new list."""
import struct
import sys


def fnv1a(data):
    h = 1469598103934665603
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


path, expr = sys.argv[1], sys.argv[2]
data = open(path, "rb").read()
body = data[:-8]
for k in range(len(body) - 8, 0, -1):
    (n,) = struct.unpack_from("<Q", body, k)
    if k + 8 + n == len(body):
        break
else:
    sys.exit("no run-state text found")
lines = body[k + 8:].decode().split("\n")
lines = eval(expr, {"lines": lines})
text = "\n".join(lines).encode()
out = body[:k] + struct.pack("<Q", len(text)) + text
open(path, "wb").write(out + struct.pack("<Q", fnv1a(out)))
