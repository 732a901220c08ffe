#!/usr/bin/env python3
"""Table of bench/other_samplers.sh's sweep.jsonl: one row per (variant, model) with the
issue-7 figures of the result against the input (f1, new flipped / self-intersecting,
topology, normal error ratio, e_mean and hausdorff ratios, volume against the ground truth
before and after), and one summary
line per variant (mean and min f1, what misses the mc64 targets).

    other_samplers_table.py SWEEP.jsonl [--summary]
"""
import json
import sys


def main(argv):
    rows, seen = [], {}
    for line in open(argv[1]):
        if line.strip():
            r = json.loads(line)
            key = (r["model"], r["variant"])
            if key in seen:  # a repeated run: the last one counts
                rows[seen[key]] = r
            else:
                seen[key] = len(rows)
                rows.append(r)
    only_summary = "--summary" in argv
    variants = []
    for r in rows:
        if r["variant"] not in variants:
            variants.append(r["variant"])
    if not only_summary:
        print("| variant | model | f1 in | f1 | new flips | new SI | topo | nerr ratio | e_mean ratio | haus ratio | vol in % | vol % |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    summary = []
    for v in variants:
        f1s, misses = [], []
        for r in rows:
            if r["variant"] != v:
                continue
            if "error" in r:
                misses.append("%s: %s" % (r["model"], r["error"]))
                continue
            i, o = r["input"], r["result"]
            nerr = o["normal_err_deg"] / i["normal_err_deg"]
            em = o["e_mean"] / i["e_mean"]
            ha = o["hausdorff"] / i["hausdorff"]
            vol_in = 100.0 * (i["volume_ratio"] - 1.0)
            vol = 100.0 * (o["volume_ratio"] - 1.0)  # against the ground truth, as the harness
            nf, nsi = o["input"]["new_flipped"], o["input"]["new_self_intersections"]
            topo = o["input"]["topology_kept"]
            f1s.append(o["f1"])
            m = r["model"]
            noisy = v.startswith("nz")  # the noise targets
            lim = 0.35 if noisy else 0.6
            rounded = v.startswith("rd")  # rounded sampling: mean f1 >= 0.80, "the same guarantees"
            if o["f1"] < (0.75 if noisy else 0.8) and not rounded: misses.append("%s f1 %.3f" % (m, o["f1"]))
            if noisy and o["flipped"] > 0.1 * i["flipped"]:
                misses.append("%s flipped %d of the input's %d (> a tenth; totals)" % (m, o["flipped"], i["flipped"]))
            if nf: misses.append("%s %d new flips" % (m, nf))
            if nsi: misses.append("%s %d new SI" % (m, nsi))
            if not topo: misses.append("%s topology" % m)
            if nerr > lim: misses.append("%s nerr %.2fx" % (m, nerr))
            if not noisy:  # the noise targets say nothing of distances and volume
                if em > 1.0: misses.append("%s e_mean %.3fx" % (m, em))
                if ha > 1.0: misses.append("%s haus %.2fx" % (m, ha))
                if abs(vol) > 0.2: misses.append("%s vol %+.2f%%" % (m, vol))
            if not only_summary:
                print("| %s | %s | %.3f | %.4f | %d | %d | %s | %.2f | %.3f | %.2f | %+.3f | %+.3f |" % (
                    v, m, i["f1"], o["f1"], nf, nsi, "kept" if topo else "CHANGED", nerr, em, ha, vol_in, vol))
        if f1s:
            summary.append("%s: mean f1 %.4f min %.3f (%d models); misses: %s" % (
                v, sum(f1s) / len(f1s), min(f1s), len(f1s), "; ".join(misses) if misses else "none"))
    print()
    for s in summary:
        print(s)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
