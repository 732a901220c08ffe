#!/usr/bin/env python3
"""Writes the malformed-input corpus of the I/O tests and EXPECTED.txt, the table of the
error each file must produce (run from tests/data/bad/). Columns, separated by ' | ':
file | location (line N, byte N or -) | substring of the error message."""
import struct

cases = []  # (name, bytes, location, substring)

def text(name, body, loc, sub):
    cases.append((name, body.encode(), loc, sub))

def binary(name, data, loc, sub):
    cases.append((name, data, loc, sub))

TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
# ---- OBJ ----
text("empty.obj", "", "-", "empty file")
text("blank.obj", "  \n\t\n", "-", "only blanks")
text("obj_nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2", "non-finite coordinate 'nan'")
text("obj_inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n", "line 3", "non-finite coordinate")
text("obj_text_coord.obj", "v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n", "line 2", "expected a number, got 'abc'")
text("obj_index_range.obj", TRI + "f 1 2 9\n", "line 4", "vertex index 9 out of range [1, 3]")
text("obj_index_zero.obj", TRI + "f 0 1 2\n", "line 4", "vertex index 0")
text("obj_relative_before.obj", TRI + "f -1 -2 -5\n", "line 4", "reaches before the first vertex")
text("obj_two_vertex_face.obj", TRI + "f 1 2 3\nf 1 2\n", "line 5", "face with 2 vertices, expected at least 3")
text("obj_no_faces.obj", TRI, "-", "no faces")
text("obj_short_vertex.obj", "v 0 0 0\nv 1 0\n", "line 2", "expected 3 coordinates")
text("obj_bad_ref.obj", TRI + "f 1/x 2 3\n", "line 4", "bad vertex reference '1/x'")
text("obj_text_index.obj", TRI + "f 1 two 3\n", "line 4", "expected a vertex index, got 'two'")
# ---- OFF ----
text("off_no_header.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "line 1", "expected the 'OFF' header")
text("off_truncated.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "line 5", "unexpected end of file: expected vertex 3 of 4")
text("off_negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "line 6", "vertex index -1 out of range [0, 3)")
text("off_face_short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "line 6", "face declares 3 vertices but lists 2")
text("off_negative_count.off", "OFF\n-3 1 0\n", "line 2", "negative vertex count")
text("off_nan.off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n", "line 4", "non-finite coordinate")
text("off_two_vertex_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "line 6", "face with 2 vertices, expected at least 3")
text("off_missing_face.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "line 7", "expected face 2 of 2")
# ---- PLY ----
HDR = ("ply\nformat %s 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n")
body_le = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
binary("ply_truncated_binary.ply", (HDR % "binary_little_endian").encode() + body_le[:20], "byte 189",
       "truncated file")
inf_body = struct.pack("<9f", 0, 0, 0, 1, float("inf"), 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2)
binary("ply_inf_binary.ply", (HDR % "binary_little_endian").encode() + inf_body, "byte 185",
       "non-finite value of vertex 2 property 'y'")
be_body = struct.pack(">9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack(">B3i", 3, 0, 1, 7)
binary("ply_index_range_be.ply", (HDR % "binary_big_endian").encode() + be_body, "byte 211",
       "vertex index 7 of face 1 out of range [0, 3)")
text("ply_bad_format.ply", "ply\nformat xml 1.0\nend_header\n", "line 2", "expected 'format ascii|")
text("ply_no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "line 4",
     "expected 'end_header'")
text("ply_index_range.ply", HDR % "ascii" + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "line 13",
     "vertex index 7 of face 1 out of range [0, 3)")
text("ply_text_in_body.ply", HDR % "ascii" + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "line 11",
     "expected vertex 2 property 'y' (a number), got 'zero'")
text("ply_two_vertex_face.ply", HDR % "ascii" + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "line 13",
     "face 1 has 2 vertices, expected at least 3")
text("ply_negative_patch.ply", (HDR % "ascii").replace("end_header", "property int patch\nend_header") +
     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 -4\n", "line 14", "negative patch label -4")
text("ply_unknown_type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\nend_header\n", "line 4",
     "unknown property type 'real'")
text("ply_not_ply.ply", "PLY file\n", "line 1", "expected 'ply' as the first line")
text("ply_truncated_ascii.ply", HDR % "ascii" + "0 0 0\n1 0 0\n0 1 0\n", "line 13",
     "unexpected end of file: expected face 1 of 1")
# ---- STL ----
tri = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
binary("stl_truncated_binary.stl", b"x" * 80 + struct.pack("<I", 2) + tri, "byte 134",
       "truncated binary STL: header declares 2 triangles")
binary("stl_short_header.stl", b"\x00" * 50, "byte 50", "expected an 84-byte header")
nan_tri = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, float("nan"), 0, 0, 0, 1, 0, 0)
binary("stl_nan_binary.stl", b"x" * 80 + struct.pack("<I", 1) + nan_tri, "byte 108",
       "non-finite vertex coordinate in triangle 1")
FACET = "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
text("stl_missing_endloop.stl", "solid t\n" + FACET + "  endfacet\nendsolid t\n", "line 7",
     "expected 'endloop' after the facet's vertices, got 'endfacet'")
text("stl_ascii_nan.stl", "solid t\n" + FACET.replace("vertex 1 0 0", "vertex 1 nan 0") +
     "    endloop\n  endfacet\nendsolid t\n", "line 5", "non-finite vertex coordinate 'nan'")
text("stl_two_vertices.stl", "solid t\n" + FACET.replace("      vertex 0 1 0\n", "") +
     "    endloop\n  endfacet\nendsolid t\n", "line 6", "facet with 2 vertices, expected at least 3")
text("stl_ascii_truncated.stl", "solid t\n" + FACET, "line 6", "unexpected end of file: expected 'endloop'")
text("stl_ascii_text_coord.stl", "solid t\n" + FACET.replace("vertex 0 1 0", "vertex 0 one 0") +
     "    endloop\n  endfacet\nendsolid t\n", "line 6", "expected a vertex coordinate, got 'one'")
# ---- other ----
text("mesh.xyz", "0 0 0\n", "-", "unknown extension '.xyz'")
# ---- scenes ----
text("scene_unknown_key.json", '{"version": 1, "colour": 3,\n "patches": [{"file": "../cube_groups.obj", "back": "solid"}],\n "materials": [{"name": "solid"}]}\n',
     "-", "/colour: unknown key 'colour'")
text("scene_wrong_type.json", '{"version": 1, "materials": [{"name": "m"}],\n "patches": [{"file": 3, "back": "m"}]}\n',
     "-", "/patches/0/file: expected a string, got number")
text("scene_bad_json.json", '{\n  "version": 1,\n  "patches": [ ,\n]}\n', "line 3", "invalid JSON")
text("scene_unknown_material.json", '{"version": 1, "materials": [{"name": "a"}],\n "patches": [{"file": "../cube_groups.obj", "back": "steel"}]}\n',
     "-", "/patches/0/back: unknown material 'steel'")
text("scene_missing_file.json", '{"version": 1, "materials": [{"name": "a"}],\n "patches": [{"file": "no_such_file.obj", "back": "a"}]}\n',
     "-", "/patches/0/file: cannot read")
text("scene_version.json", '{"version": 2, "patches": []}\n', "-", "/version: unsupported scene version 2")
text("scene_nothing.json", '{"version": 1}\n', "-", "nothing to load")
text("scene_nested_unknown.json", '{"version": 1, "materials": [{"name": "a", "colour": [1, 0, 0]}],\n "patches": [{"file": "../cube_groups.obj", "back": "a"}]}\n',
     "-", "/materials/0/colour: unknown key")
text("scene_bad_group.json", '{"version": 1, "materials": [{"name": "steel"}],\n "patches": [{"file": "../cube_groups.obj", "groups": {"sides": {"back": "steel"}}}]}\n',
     "-", "group 'lid' of")

with open("EXPECTED.txt", "w") as f:
    f.write("# Malformed inputs and the error each must give (generated by make_bad_files.py).\n")
    f.write("# file | location (line N, byte N or -) | substring of the message\n")
    for name, data, loc, sub in cases:
        with open(name, "wb") as g:
            g.write(data)
        f.write("%s | %s | %s\n" % (name, loc, sub))
print(len(cases), "files")
