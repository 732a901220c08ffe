#!/usr/bin/env python3
"""Per-variant summary of quality harness jsonl files (recover rows against input rows).
usage: bench/harness_summary.py FILE.jsonl [FILE2.jsonl ...]"""
import json, sys, collections
rows = []
for f in sys.argv[1:]:
    rows += [json.loads(l) for l in open(f) if l.strip()]
inp = {(r['model'], r['variant']): r['figures'] for r in rows if r['method'] == 'input'}
by = collections.defaultdict(list)
for r in rows:
    if r['method'] == 'recover':
        by[r['variant']].append(r)
for v, rs in by.items():
    f1 = [r['figures']['f1'] for r in rs]
    away = sum(r['figures'].get('input', {}).get('flipped_away_from_input', 0) for r in rs)
    off = sum(r['figures'].get('input', {}).get('flipped_away_off_edge', 0) for r in rs)
    print(f"== {v}: mean f1 {sum(f1)/len(f1):.4f} min {min(f1):.3f} n={len(rs)} "
          f"flipped away {away} (off edge {off})")
    for r in sorted(rs, key=lambda r: r['model']):
        g = r['figures']; i = inp.get((r['model'], v), {})
        gi = g.get('input', {})
        ne = g['normal_err_deg'] / i['normal_err_deg'] if i else float('nan')
        em = g['e_mean'] / i['e_mean'] if i else float('nan')
        hd = g['hausdorff'] / i['hausdorff'] if i else float('nan')
        flag = []
        if gi.get('new_flipped', 0): flag.append(f"FLIP+{gi['new_flipped']}")
        if gi.get('new_self_intersections', 0): flag.append(f"SI+{gi['new_self_intersections']}")
        if not gi.get('topology_kept', True): flag.append("TOPO")
        # si14: contacts of triangles that share points (absent in older files)
        if gi.get('new_shared_point_crossings', 0): flag.append(f"SP+{gi['new_shared_point_crossings']}")
        if gi.get('new_edge_folds', 0): flag.append(f"FOLD+{gi['new_edge_folds']}")
        # session 30: new flips by place that are not the edge effect (absent in older files)
        if gi.get('flipped_away_off_edge', 0): flag.append(f"OFF+{gi['flipped_away_off_edge']}")
        print(f"  {r['model']:18s} f1 {g['f1']:.3f} nerr {g['normal_err_deg']:.3f} ({ne:.2f}x) "
              f"em {em:.2f}x hd {hd:.2f}x slr {g['sharp_len_ratio']:.2f} vol {g.get('volume_ratio',0):.4f} {' '.join(flag)}")
