#!/usr/bin/env python3
"""Writes a copy of a saved network or model (.npz) whose meta entry is replaced: the hostile-input
tests' way to make a file with a given meta. Usage: rewrite_meta.py IN OUT EXPR, where EXPR is a
Python expression of `m` (the meta as a dict) giving the new meta as a dict or as raw JSON text."""
import ast, json, struct, sys, zipfile


def npy_unicode(text):
    """A 0-d numpy array of dtype <U{n}: what the project writes as 'meta'."""
    body = text.encode("utf-32-le")
    header = "{'descr': '<U%d', 'fortran_order': False, 'shape': (), }" % max(1, len(text))
    pad = 64 - (10 + len(header) + 1) % 64
    header = header + " " * pad + "\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode("latin1") + body


def read_meta(raw):
    n = struct.unpack("<H", raw[8:10])[0]
    header = ast.literal_eval(raw[10:10 + n].decode("latin1"))
    assert header["descr"].startswith("<U")
    return raw[10 + n:].decode("utf-32-le").rstrip("\0")


src, dst, expr = sys.argv[1:4]
with zipfile.ZipFile(src) as z:
    members = {name: z.read(name) for name in z.namelist()}
m = json.loads(read_meta(members["meta.npy"]))
new = eval(expr, {"json": json}, {"m": m})
members["meta.npy"] = npy_unicode(new if isinstance(new, str) else json.dumps(new))
with zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as z:
    for name, data in members.items():
        z.writestr(name, data)
