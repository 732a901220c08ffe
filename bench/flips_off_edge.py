#!/usr/bin/env python3
"""Lists the new flips by place that are not the edge effect, from quality harness jsonl
files (figures.input.off_edge_flips, written since session 30; docs/quality.md "Reading
flipped next to an edge"). One line per triangle: the file's row, its centroid (model
units, for `bench/flip_trace --at`), the angle to the nearest GT face, the smallest angle
to a GT face at most half an edge farther, and the distance to the nearest GT feature edge
in mean input edges.
usage: bench/flips_off_edge.py FILE.jsonl [FILE2.jsonl ...]"""
import json, sys

if len(sys.argv) < 2:
    sys.exit(__doc__)
total = 0
for name in sys.argv[1:]:
    for n, line in enumerate(open(name), 1):
        if not line.strip():
            continue
        r = json.loads(line)
        gi = r['figures'].get('input', {})
        places = gi.get('off_edge_flips', [])
        count = gi.get('flipped_away_off_edge', len(places))
        if count > len(places):
            print(f"{name}:{n} {r['model']} {r['variant']} {r['method']}: {count} such triangles, "
                  f"the first {len(places)} listed (QualityOptions::max_listed_flips)")
        for x, y, z, nearest, near, edge in places:
            edge_s = 'none' if edge is None else f"{edge:.2f}"
            print(f"{name}:{n} {r['model']} {r['variant']} {r['method']} at {x:.4f},{y:.4f},{z:.4f} "
                  f"nearest {nearest:.1f} deg, near {near:.1f} deg, {edge_s} edges from a feature")
        total += count
print(f"{total} flipped triangles not the edge effect")
