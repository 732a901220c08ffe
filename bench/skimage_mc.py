#!/usr/bin/env python3
"""Another marching cubes: scikit-image's measure.marching_cubes (Lewiner et al. 2003) on a
signed distance field written by bench/sampler_variants --field (NAME_field.npy, a[i,j,k] =
node (i,j,k), negative inside, sidecar NAME_field.npy.json with origin and spacing).

    skimage_mc.py FIELD.npy OUT.obj [--method lewiner|lorensen]

Writes an OBJ (one group outside|solid) oriented outward. Exit status 3 when scikit-image
is missing (Debian: apt-get install python3-skimage), 1 on other errors.
Used by bench/other_samplers.sh; docs/quality.md "Other samplers and grid placements".
"""
import json
import os
import sys

try:
    import numpy as np
    from skimage import measure
except ImportError as e:  # optional tooling: say so clearly
    sys.stderr.write("skimage_mc.py: scikit-image is missing (%s); install python3-skimage\n" % e)
    sys.exit(3)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    method = "lewiner"
    if "--method" in argv:
        method = argv[argv.index("--method") + 1]
        args.remove(method)
    if len(args) != 2:
        sys.stderr.write(__doc__)
        return 2
    field_path, out_path = args
    field = np.load(field_path)
    side = field_path + ".json"
    origin, spacing = [0.0, 0.0, 0.0], 1.0
    if os.path.exists(side):
        meta = json.load(open(side))
        origin = meta.get("origin", origin)
        spacing = float(meta.get("spacing", spacing))
    verts, faces, _, _ = measure.marching_cubes(field, level=0.0, spacing=(spacing,) * 3, method=method)
    verts = verts + np.asarray(origin, dtype=float)
    # outward orientation: the signed volume must be positive
    a, b, c = verts[faces[:, 0]], verts[faces[:, 1]], verts[faces[:, 2]]
    if np.einsum("ij,ij->i", a, np.cross(b, c)).sum() < 0.0:
        faces = faces[:, ::-1]
    tmp = out_path + ".tmp"
    with open(tmp, "w") as f:
        f.write("# scikit-image measure.marching_cubes (%s) of %s\n" % (method, field_path))
        f.write("".join("v %.17g %.17g %.17g\n" % tuple(v) for v in verts))
        f.write("g outside|solid\n")
        f.write("".join("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1) for t in faces))
    os.replace(tmp, out_path)
    print("%s: %d triangles (%s)" % (out_path, len(faces), method))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except Exception as e:  # noqa: BLE001 - a clear message, not a trace
        sys.stderr.write("skimage_mc.py: %s\n" % e)
        sys.exit(1)
