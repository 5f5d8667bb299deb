#!/usr/bin/env python3
"""Before/after frame times of two skyglass-bench builds: reads DIR/before_{1,2}.csv
and DIR/after_{1,2}.csv (`skyglass-bench frames --csv`, the two binaries run
alternately), takes per case the mean of the two rounds' avg_ms, and prints the
median over cases, the median per-case ratio and the round-to-round noise.
usage: compare_frames_ab.py DIR"""
import csv, statistics, sys
DIR = sys.argv[1] if len(sys.argv) > 1 else "."
def load(prefix):
    cases = {}
    for r in (1, 2):
        with open(f"{DIR}/{prefix}_{r}.csv") as f:
            for row in csv.DictReader(f):
                key = (row["scene"], row["view"], row["technique"], row["sky_path"], row["lighting"])
                cases.setdefault(key, []).append(float(row["avg_ms"]))
    return {k: sum(v) / len(v) for k, v in cases.items()}
before, after = load("before"), load("after")
keys = sorted(set(before) & set(after))
ratios = [after[k] / before[k] for k in keys]
print(f"cases: {len(keys)}")
print(f"median frame ms: before {statistics.median(before[k] for k in keys):.2f}, after {statistics.median(after[k] for k in keys):.2f}")
print(f"median after/before per case: {statistics.median(ratios):.3f} (quartiles {statistics.quantiles(ratios, n=4)[0]:.3f}..{statistics.quantiles(ratios, n=4)[2]:.3f})")
for lighting in ("plain", "atmosphere"):
    ks = [k for k in keys if k[4] == lighting]
    if ks:
        print(f"  {lighting}: median before {statistics.median(before[k] for k in ks):.2f} ms, after {statistics.median(after[k] for k in ks):.2f} ms, median ratio {statistics.median(after[k]/before[k] for k in ks):.3f}")
# round-to-round noise of the same binary
def rounds(prefix):
    out = {}
    for r in (1, 2):
        with open(f"{DIR}/{prefix}_{r}.csv") as f:
            for row in csv.DictReader(f):
                out.setdefault((row["scene"], row["view"], row["technique"], row["sky_path"], row["lighting"]), []).append(float(row["avg_ms"]))
    return [v[1] / v[0] for v in out.values() if len(v) == 2]
print(f"noise: median round2/round1, before {statistics.median(rounds('before')):.3f}, after {statistics.median(rounds('after')):.3f}")
