#!/usr/bin/env python3
"""Diff two harness jsonl files, recover rows: f1, normal error, e_mean, new flips/SI per model+variant.
usage: bench/harness_compare.py OLD.jsonl NEW.jsonl   (only rows present in both; '*' marks changes)"""
import json, sys
def load(f):
    d = {}
    for l in open(f):
        if not l.strip(): continue
        r = json.loads(l)
        if r['method'] == 'recover': d[(r['variant'], r['model'])] = r['figures']
    return d
a, b = load(sys.argv[1]), load(sys.argv[2])
for k in sorted(set(a) & set(b)):
    x, y = a[k], b[k]
    def nf(g): return g.get('input', {}).get('new_flipped', 0), g.get('input', {}).get('new_self_intersections', 0)
    ch = '*' if (abs(x['f1'] - y['f1']) > 5e-4 or abs(x['normal_err_deg'] - y['normal_err_deg']) > 5e-3 or nf(x) != nf(y)) else ' '
    print(f"{ch} {k[0]:10s} {k[1]:18s} f1 {x['f1']:.3f}->{y['f1']:.3f} nerr {x['normal_err_deg']:.3f}->{y['normal_err_deg']:.3f} "
          f"em {x['e_mean']:.2e}->{y['e_mean']:.2e} flip/si {nf(x)}->{nf(y)}")
