#!/usr/bin/env python3
"""Compares two `cipher-bench replan` runs of the same instances (replan.csv before, after).

Per count of changed robots: replans, cold fallbacks (warm = 0), latency p50 / p90 / p99 / max
(nearest rank), mean and sum; then the replans that went cold before and are warm after, and the
replans warm in both whose replanned robots differ. Usage: compare_replans.py BEFORE AFTER
"""
import csv
import statistics
import sys


def load(path):
    rows = {}
    for r in csv.DictReader(open(path)):
        key = (r["family"], r["seed"], r["changed"], r["trial"])
        rows[key] = {"warm": int(r["warm"] or 0), "t": float(r["replan_s"] or 0), "replanned": int(r["replanned"] or 0),
                     "ratio": float(r["ratio"] or 0), "inputs": (r["t0"], r[None][0] if None in r else "")}
    return rows


def quantile(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, max(0, int(round(p * (len(v) - 1)))))]


def main():
    before, after = load(sys.argv[1]), load(sys.argv[2])
    same = [k for k in before if k in after and before[k]["inputs"] == after[k]["inputs"]]
    print(f"replans {len(before)} / {len(after)}, same inputs {len(same)}")
    for name, d in (("before", before), ("after", after)):
        for changed in ("1", "2", "4", None):
            keys = [k for k in d if changed is None or k[2] == changed]
            t = [d[k]["t"] for k in keys]
            cold = sum(1 for k in keys if d[k]["warm"] == 0)
            print(f"{name} changed={changed or 'all'}: n={len(keys)} cold={cold} p50={quantile(t, .5):.4f} "
                  f"p90={quantile(t, .9):.4f} p99={quantile(t, .99):.4f} max={max(t):.3f} "
                  f"mean={statistics.mean(t):.4f} sum={sum(t):.2f} "
                  f"ratio_p50={quantile([d[k]['ratio'] for k in keys], .5):.4f}")
    flipped = [k for k in same if before[k]["warm"] == 0 and after[k]["warm"] == 1]
    print(f"cold before, warm after: {len(flipped)}")
    for k in flipped:
        print(f"  {k}: before {before[k]['t']:.3f} s, after {after[k]['t']:.3f} s, {after[k]['replanned']} replanned")
    differ = [k for k in same if before[k]["warm"] == after[k]["warm"] == 1
              and before[k]["replanned"] != after[k]["replanned"]]
    print(f"warm in both, other replanned robots: {len(differ)}")
    for k in differ:
        print(f"  {k}: before {before[k]['replanned']} in {before[k]['t']:.3f} s, "
              f"after {after[k]['replanned']} in {after[k]['t']:.3f} s")


if __name__ == "__main__":
    main()
