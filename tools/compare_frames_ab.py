#!/usr/bin/env python3
"""Before/after frame times of two skyglass-bench builds: reads DIR/before_{1,2}.csv
and DIR/after_{1,2}.csv (`skyglass-bench frames --csv`, the two binaries run
alternately), takes per case the mean of the two rounds' avg_ms, and prints the
median over cases, the median per-case ratio and the round-to-round noise.
usage: compare_frames_ab.py DIR"""
import csv
import statistics
import sys

DIR = sys.argv[1] if len(sys.argv) > 1 else "."


def rounds(prefix):
    """Per case (scene, view, technique, sky path, lighting): avg_ms of round 1 and 2."""
    cases = {}
    for r in (1, 2):
        with open(f"{DIR}/{prefix}_{r}.csv") as f:
            for row in csv.DictReader(f):
                key = (row["scene"], row["view"], row["technique"], row["sky_path"], row["lighting"])
                cases.setdefault(key, []).append(float(row["avg_ms"]))
    return cases


def mean_of(cases):
    return {k: sum(v) / len(v) for k, v in cases.items()}


def noise(cases):
    return statistics.median(v[1] / v[0] for v in cases.values() if len(v) == 2)


before_rounds, after_rounds = rounds("before"), rounds("after")
before, after = mean_of(before_rounds), mean_of(after_rounds)
keys = sorted(set(before) & set(after))
ratios = [after[k] / before[k] for k in keys]
quartiles = statistics.quantiles(ratios, n=4)
print(f"cases: {len(keys)}")
print(f"median frame ms: before {statistics.median(before[k] for k in keys):.2f}, "
      f"after {statistics.median(after[k] for k in keys):.2f}")
print(f"median after/before per case: {statistics.median(ratios):.3f} "
      f"(quartiles {quartiles[0]:.3f}..{quartiles[2]:.3f})")
for lighting in ("plain", "atmosphere"):
    ks = [k for k in keys if k[4] == lighting]
    if ks:
        print(f"  {lighting}: median before {statistics.median(before[k] for k in ks):.2f} ms, "
              f"after {statistics.median(after[k] for k in ks):.2f} ms, "
              f"median ratio {statistics.median(after[k] / before[k] for k in ks):.3f}")
print(f"noise: median round2/round1, before {noise(before_rounds):.3f}, after {noise(after_rounds):.3f}")
