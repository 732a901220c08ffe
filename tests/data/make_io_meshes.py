#!/usr/bin/env python3
"""Regenerates the small hand-checkable meshes of the I/O tests (run from tests/data/).
scene_two_materials/: two unit cubes stacked along z (a below, b above) as three files
in three formats; cube_groups.obj: a unit cube in two OBJ groups with one material."""
def box(z0, z1, skip):
    x0, x1, y0, y1 = 0.0, 1.0, 0.0, 1.0
    quads = {
        'bottom': [(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)],
        'top': [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],
        'front': [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)],
        'back': [(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)],
        'left': [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)],
        'right': [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)],
    }
    tris = []
    for k, q in quads.items():
        if k in skip:
            continue
        tris += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
    return tris

def index(tris):
    pts, m, out = [], {}, []
    for t in tris:
        ids = []
        for p in t:
            if p not in m:
                m[p] = len(pts)
                pts.append(p)
            ids.append(m[p])
        out.append(tuple(ids))
    return pts, out

def g(v):
    return repr(float(v))

a = box(0.0, 1.0, {'top'})
with open('scene_two_materials/a_outer.stl', 'w') as f:
    f.write('solid a_outer\n')
    for t in a:
        f.write('  facet normal 0 0 0\n    outer loop\n')
        for p in t:
            f.write('      vertex %s %s %s\n' % tuple(map(g, p)))
        f.write('    endloop\n  endfacet\n')
    f.write('endsolid a_outer\n')
pts, T = index(box(1.0, 2.0, {'bottom'}))
with open('scene_two_materials/b_outer.ply', 'w') as f:
    f.write('ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n'
            'property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n'
            % (len(pts), len(T)))
    for p in pts:
        f.write('%s %s %s\n' % tuple(map(g, p)))
    for t in T:
        f.write('3 %d %d %d\n' % t)
q = [(0.0, 0.0, 1.0), (1.0, 0.0, 1.0), (1.0, 1.0, 1.0), (0.0, 1.0, 1.0)]
with open('scene_two_materials/interface.off', 'w') as f:
    f.write('OFF\n# interface between a (below) and b (above), normal +z\n4 2 0\n')
    for p in q:
        f.write('%s %s %s\n' % tuple(map(g, p)))
    f.write('3 0 1 2\n3 0 2 3\n')
pts, T = index(box(0.0, 1.0, set()))
with open('cube_groups.obj', 'w') as f:
    f.write('# unit cube, two groups\nmtllib cube_groups.mtl\n')
    for p in pts:
        f.write('v %s %s %s\n' % tuple(map(g, p)))
    f.write('g sides\nusemtl steel\n')
    for t in T[:10]:
        f.write('f %d %d %d\n' % tuple(i + 1 for i in t))
    f.write('g lid\nusemtl steel\n')
    for t in T[10:]:
        f.write('f %d %d %d\n' % tuple(i + 1 for i in t))
with open('cube_groups.mtl', 'w') as f:
    f.write('newmtl steel\nKd 0.5 0.5 0.6\n')
