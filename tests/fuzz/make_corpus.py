#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer targets into tests/fuzz/corpus/<target>/:
small valid files of every format and encoding (good seeds let libFuzzer reach deep
code fast) plus copies of the malformed test files in tests/data. Re-run to refresh."""
import os, shutil, struct, glob

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
C = os.path.join(HERE, "corpus")

P = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 0.5, 1.25)]
T = [(0, 2, 1), (0, 3, 2), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)]
L = [0, 0, 1, 1, 1, 1]

def put(target, name, data):
    d = os.path.join(C, target)
    os.makedirs(d, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(d, name), mode) as f:
        f.write(data)

def copy_glob(target, pattern):
    for p in glob.glob(os.path.join(ROOT, pattern)):
        shutil.copy(p, os.path.join(C, target, os.path.basename(p)))

def main():
    shutil.rmtree(C, ignore_errors=True)
    # OFF
    off = "OFF\n%d %d 0\n" % (len(P), len(T)) + "".join("%g %g %g\n" % p for p in P) + \
          "".join("3 %d %d %d\n" % t for t in T)
    put("fuzz_off", "pyramid.off", off)
    put("fuzz_off", "quad.off", "OFF\n# comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    copy_glob("fuzz_off", "tests/data/bad/*.off")
    copy_glob("fuzz_off", "tests/data/scene_two_materials/*.off")
    # OBJ
    obj = "".join("v %g %g %g\n" % p for p in P) + "g base\nusemtl steel\n" + \
          "".join("f %d %d %d\n" % tuple(i + 1 for i in t) for t in T[:2]) + "g roof\n" + \
          "".join("f %d/%d %d/%d %d/%d\n" % (t[0] + 1, 1, t[1] + 1, 1, t[2] + 1, 1) for t in T[2:])
    put("fuzz_obj", "pyramid.obj", "vt 0 0\n" + obj)
    put("fuzz_obj", "negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf -4 -3 -2\nf -3 -1 -2\no part\nf 1 2 4 3\n")
    copy_glob("fuzz_obj", "tests/data/bad/*.obj")
    copy_glob("fuzz_obj", "tests/data/*.obj")
    # PLY
    hdr = "ply\nformat %s 1.0\ncomment seed\nelement vertex %d\nproperty float x\nproperty float y\n" \
          "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n" \
          "element face %d\nproperty list uchar int vertex_indices\nproperty int patch\nend_header\n"
    ascii = hdr % ("ascii", len(P), len(T)) + "".join("%g %g %g 255 0 0\n" % p for p in P) + \
            "".join("3 %d %d %d %d\n" % (t + (l,)) for t, l in zip(T, L))
    put("fuzz_ply", "ascii.ply", ascii)
    for enc, e in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        b = (hdr % (enc, len(P), len(T))).encode()
        for p in P:
            b += struct.pack(e + "fffBBB", *p, 0, 255, 0)
        for t, l in zip(T, L):
            b += struct.pack(e + "Biiii", 3, *t, l)
        put("fuzz_ply", enc + ".ply", b)
    dhdr = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
            "property double y\nproperty double z\nelement face 1\n"
            "property list uint8 uint32 vertex_indices\nend_header\n").encode()
    put("fuzz_ply", "double.ply", dhdr + struct.pack("<9d", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<BIII", 3, 0, 1, 2))
    copy_glob("fuzz_ply", "tests/data/bad/*.ply")
    copy_glob("fuzz_ply", "tests/data/scene_two_materials/*.ply")
    # STL
    def nrm(t):
        return (0.0, 0.0, 1.0)
    s = "solid seed\n"
    for t in T:
        s += " facet normal 0 0 1\n  outer loop\n" + "".join("   vertex %g %g %g\n" % P[i] for i in t) + \
             "  endloop\n endfacet\n"
    put("fuzz_stl", "ascii.stl", s + "endsolid seed\n")
    b = b"binary seed".ljust(80, b" ") + struct.pack("<I", len(T))
    for t in T:
        b += struct.pack("<3f", *nrm(t)) + b"".join(struct.pack("<3f", *P[i]) for i in t) + b"\0\0"
    put("fuzz_stl", "binary.stl", b)
    copy_glob("fuzz_stl", "tests/data/bad/*.stl")
    copy_glob("fuzz_stl", "tests/data/scene_two_materials/*.stl")
    # scenes (the target provides cube.off and cube.obj with groups a, b in its folder)
    put("fuzz_scene", "mesh.json", '{"version": 1, "materials": [{"name": "a"}, {"name": "b"}],\n'
        ' "patches": [{"file": "cube.off", "name": "cube", "front": "outside", "back": "a"},\n'
        '  {"file": "cube.obj", "groups": {"a": {"name": "ga", "front": "outside", "back": "b"},'
        ' "b": {"name": "gb", "front": "a", "back": "b"}}}],\n "weld": {"tolerance_rel": 1e-6}}\n')
    put("fuzz_scene", "implicit.json", '{"version": 1, "materials": [{"name": "steel"}], "ground_truth": {"implicit":'
        ' {"solids": [{"material": "steel", "shape": {"type": "difference", "children": ['
        '{"type": "box", "min": [0,0,0], "max": [1,1,1], "rounding": 0.1},'
        '{"type": "cylinder", "center": [0.5,0.5,0.5], "axis": [0,0,1], "radius": 0.2, "height": 2}]}}]}}}\n')
    copy_glob("fuzz_scene", "tests/data/bad/*.json")
    copy_glob("fuzz_scene", "tests/data/scene_two_materials/*.json")
    copy_glob("fuzz_scene", "models/*.json")
    # batch files
    with open(os.path.join(ROOT, "docs/batch-format.md")) as f:
        md = f.read()
    i = md.index("```json") + len("```json")
    put("fuzz_batch", "doc_example.json", md[i:md.index("```", i)])
    put("fuzz_batch", "minimal.json", '{"version": 1, "jobs": [{"name": "a", "input": "a.obj", "steps": ["recover"],'
        ' "outputs": {"mesh": "b.obj"}}]}\n')
    # volumes: first byte picks vtk (0), npy (1), raw (2); two files are split by "#--#"
    for p in glob.glob(os.path.join(ROOT, "tests/data/volumes/*/*.vtk")):
        put("fuzz_volume", os.path.basename(p), b"\0" + open(p, "rb").read())
    for p in glob.glob(os.path.join(ROOT, "tests/data/volumes/*/*.npy")):
        data = open(p, "rb").read()
        side = p + ".json"
        if os.path.exists(side):
            data = open(side, "rb").read() + b"#--#" + data
        put("fuzz_volume", os.path.basename(p), b"\1" + data)
    for p in glob.glob(os.path.join(ROOT, "tests/data/volumes/*/raw_*.json")):
        raw = p[:-5] + ".raw"
        data = open(p, "rb").read() + b"#--#" + (open(raw, "rb").read() if os.path.exists(raw) else b"")
        put("fuzz_volume", os.path.basename(p), b"\2" + data)
    small = '{"dims": [3, 3, 3], "spacing": 0.5, "origin": [0, 0, 0], "type": "float32"}'
    vals = b"".join(struct.pack("<f", 1.0 if (i == 13) else -1.0) for i in range(27))
    put("fuzz_volume", "raw_small.json", b"\2" + small.encode() + b"#--#" + vals)
    # recover: byte 0 even = jittered lattice box, odd = free soup
    put("fuzz_recover", "box_flat", bytes([0, 2, 2, 2]) + bytes([128]) * 200)
    put("fuzz_recover", "box_jitter", bytes([2, 3, 1, 2]) + bytes((i * 37) % 256 for i in range(300)))
    put("fuzz_recover", "box_holes", bytes([4, 1, 1, 1, 128, 128, 128] * 8) + bytes([0, 1, 2, 3] * 4) + b"\1")
    put("fuzz_recover", "soup", bytes([1, 6, 0, 0, 1, 0, 5, 0, 4, 0, 21, 0, 16, 64, 12]) +
        bytes([0, 1, 2, 0, 2, 3, 1, 2, 4, 0, 1, 5, 2, 3, 4]))

if __name__ == "__main__":
    main()
