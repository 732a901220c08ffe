#!/usr/bin/env python3
"""Writes the small volume-file corpus used by tests/sampling_volume_test.cpp.

good/: every file holds the field v(i, j, k) = i + 10 j + 100 k on a 4 x 3 x 2 node grid
(CELL_DATA: on the 4 x 3 x 2 cell centres), so a test can check the axis mapping.
bad/: one defect per file; the test expects an IoError naming the file.
Run from this folder: python3 make_corpus.py (no third-party modules needed).
"""
import json
import math
import os
import struct

NX, NY, NZ = 4, 3, 2


def val(i, j, k):
    return i + 10 * j + 100 * k


def xfastest():
    return [val(i, j, k) for k in range(NZ) for j in range(NY) for i in range(NX)]


def corder():  # a[i, j, k], last index fastest
    return [val(i, j, k) for i in range(NX) for j in range(NY) for k in range(NZ)]


def vtk_header(enc, dims=(NX, NY, NZ), spacing="0.5 0.5 0.5", kind="POINT_DATA", count=None,
               typ="double", dataset="STRUCTURED_POINTS", magic="# vtk DataFile Version 3.0"):
    n = count if count is not None else dims[0] * dims[1] * dims[2]
    return (f"{magic}\ncorpus\n{enc}\nDATASET {dataset}\nDIMENSIONS {dims[0]} {dims[1]} {dims[2]}\n"
            f"ORIGIN 1 2 3\nSPACING {spacing}\n{kind} {n}\nSCALARS v {typ} 1\nLOOKUP_TABLE default\n")


def ascii_values(vals, per_line=6):
    out = []
    for s in range(0, len(vals), per_line):
        out.append(" ".join(str(v) for v in vals[s:s + per_line]))
    return "\n".join(out) + "\n"


def npy(descr, shape, payload, fortran=False, magic=b"\x93NUMPY"):
    header = "{'descr': '%s', 'fortran_order': %s, 'shape': (%s), }" % (
        descr, "True" if fortran else "False", ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else ""))
    while (10 + len(header) + 1) % 64:
        header += " "
    header += "\n"
    return magic + b"\x01\x00" + struct.pack("<H", len(header)) + header.encode() + payload


def write(path, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(path, mode) as f:
        f.write(data)


os.makedirs("good", exist_ok=True)
os.makedirs("bad", exist_ok=True)
v = xfastest()

# ---- good ----
write("good/ascii_double.vtk", vtk_header("ASCII") + ascii_values(v))
write("good/binary_float.vtk", vtk_header("BINARY", typ="float").encode() + struct.pack(">%df" % len(v), *v) + b"\n")
write("good/binary_short.vtk", vtk_header("BINARY", typ="short").encode() + struct.pack(">%dh" % len(v), *v))
write("good/cell_data.vtk", vtk_header("ASCII", dims=(NX + 1, NY + 1, NZ + 1), kind="CELL_DATA", count=NX * NY * NZ) + ascii_values(v))
write("good/c_order_f32.npy", npy("<f4", (NX, NY, NZ), struct.pack("<%df" % len(v), *corder())))
write("good/fortran_u8.npy", npy("|u1", (NX, NY, NZ), bytes(x % 256 for x in v), fortran=True))
write("good/big_f8.npy", npy(">f8", (NX, NY, NZ), struct.pack(">%dd" % len(v), *corder())))
write("good/big_f8.npy.json", json.dumps({"origin": [1, 2, 3], "spacing": 0.5}) + "\n")
write("good/raw_u16_big.raw", struct.pack(">%dH" % len(v), *v))
write("good/raw_u16_big.json", json.dumps({"dims": [NX, NY, NZ], "spacing": [0.5, 0.5, 0.5], "origin": [1, 2, 3],
                                           "type": "uint16", "endian": "big"}) + "\n")

# ---- bad ----
write("bad/vtk_bad_magic.vtk", vtk_header("ASCII", magic="# vtk file") + ascii_values(v))
write("bad/vtk_bad_encoding.vtk", vtk_header("TEXT") + ascii_values(v))
write("bad/vtk_too_few_values.vtk", vtk_header("ASCII") + ascii_values(v[:-3]))
write("bad/vtk_too_many_values.vtk", vtk_header("ASCII") + ascii_values(v + [1, 2]))
write("bad/vtk_nan.vtk", vtk_header("ASCII") + ascii_values(v[:5] + ["nan"] + v[6:]))
write("bad/vtk_not_a_number.vtk", vtk_header("ASCII") + ascii_values(v[:5] + ["1.2.3"] + v[6:]))
write("bad/vtk_binary_truncated.vtk", vtk_header("BINARY").encode() + struct.pack(">%dd" % (len(v) - 4), *v[:-4]))
inf_vals = list(v)
inf_vals[7] = math.inf
write("bad/vtk_binary_inf.vtk", vtk_header("BINARY").encode() + struct.pack(">%dd" % len(v), *inf_vals))
write("bad/vtk_anisotropic.vtk", vtk_header("ASCII", spacing="0.5 0.5 1.0") + ascii_values(v))
write("bad/vtk_unstructured.vtk", vtk_header("ASCII", dataset="UNSTRUCTURED_GRID") + ascii_values(v))
write("bad/vtk_flat_dims.vtk", vtk_header("ASCII", dims=(NX * NY, 1, NZ)) + ascii_values(v))
write("bad/vtk_count_mismatch.vtk", vtk_header("ASCII", count=len(v) + 1) + ascii_values(v))
write("bad/vtk_bit_type.vtk", vtk_header("ASCII", typ="bit") + ascii_values(v))
write("bad/vtk_empty.vtk", "")
write("bad/npy_bad_magic.npy", npy("<f8", (NX, NY, NZ), struct.pack("<%dd" % len(v), *v), magic=b"\x93NUMPZ"))
write("bad/npy_complex.npy", npy("<c16", (NX, NY, NZ), bytes(16 * len(v))))
write("bad/npy_2d.npy", npy("<f8", (NX * NY, NZ), struct.pack("<%dd" % len(v), *v)))
write("bad/npy_short_data.npy", npy("<f8", (NX, NY, NZ), struct.pack("<%dd" % (len(v) - 1), *v[:-1])))
nan_vals = list(corder())
nan_vals[3] = math.nan
write("bad/npy_nan.npy", npy("<f4", (NX, NY, NZ), struct.pack("<%df" % len(v), *nan_vals)))
write("bad/npy_truncated_header.npy", b"\x93NUMPY\x01\x00\x40\x00{'descr'")
write("bad/raw_missing_dims.raw", struct.pack("<%dd" % len(v), *v))
write("bad/raw_missing_dims.json", json.dumps({"type": "float64"}) + "\n")
write("bad/raw_size_mismatch.raw", struct.pack("<%dd" % (len(v) + 2), *(v + [0, 0])))
write("bad/raw_size_mismatch.json", json.dumps({"dims": [NX, NY, NZ], "type": "float64"}) + "\n")
write("bad/raw_bad_type.raw", struct.pack("<%dd" % len(v), *v))
write("bad/raw_bad_type.json", json.dumps({"dims": [NX, NY, NZ], "type": "complex128"}) + "\n")
write("bad/raw_syntax_error.json", '{"dims": [4, 3, 2], "type": "float64",,}\n')
write("bad/raw_nan.raw", struct.pack("<%dd" % len(v), *nan_vals))
write("bad/raw_nan.json", json.dumps({"dims": [NX, NY, NZ], "type": "float64"}) + "\n")
write("bad/raw_no_sidecar.raw", struct.pack("<%dd" % len(v), *v))
write("bad/raw_negative_spacing.raw", struct.pack("<%dd" % len(v), *v))
write("bad/raw_negative_spacing.json", json.dumps({"dims": [NX, NY, NZ], "type": "float64", "spacing": -1}) + "\n")
write("bad/unknown_extension.vol", "x")
