#!/usr/bin/env python3
"""Sky luminance error of one LUT setting against another, through `skyglass sky`.

Builds a grid of viewers (altitude x view zenith x sun zenith x azimuth), runs
`skyglass sky` once with the reference knobs and once with the test knobs, and
prints max / p99 / mean of the relative luminance error, overall and split into
sun above / below the horizon. The denominator is max(L_ref, floor * L_max(sun)),
L_max(sun) the brightest reference luminance of that sun zenith: radiance below
1e-3 of the brightest sky at the same sun counts by its absolute error (the same
floor as the accuracy tests).

  tools/atmosphere/sky_error.py --skyglass build/skyglass --test "--lut-preset fast"
"""
import argparse
import csv
import os
import shlex
import subprocess
import sys
import tempfile


def grid():
    rows = []
    altitudes = [1.5, 1000.0, 10000.0]
    view = list(range(0, 181, 5)) + [88, 89, 89.5, 90.5, 91, 92]
    sun = list(range(0, 91, 10)) + [85, 92, 95, 98]
    azimuth = [0, 30, 60, 90, 135, 180]
    for a in altitudes:
        for s in sun:
            for v in view:
                for z in azimuth:
                    rows.append((a, v, s, z))
    return rows


def run_sky(skyglass, knobs, queries, out):
    cmd = [skyglass, "sky", "--in", queries, "--out", out] + shlex.split(knobs)
    subprocess.run(cmd, check=True)
    with open(out) as f:
        return [row for row in csv.DictReader(f)]


def stats(values):
    if not values:
        return "n=0"
    v = sorted(values)
    p99 = v[min(len(v) - 1, int(0.99 * len(v) + 0.999999) - 1)]
    return "n=%d max %.3e p99 %.3e mean %.3e" % (len(v), v[-1], p99, sum(v) / len(v))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--skyglass", default="build/skyglass")
    p.add_argument("--reference", default="", help="knobs of the reference run (default: the defaults)")
    p.add_argument("--test", required=True, help='knobs of the tested run, e.g. "--lut-preset fast"')
    p.add_argument("--floor", type=float, default=1e-3)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as d:
        queries = os.path.join(d, "q.csv")
        with open(queries, "w") as f:
            f.write("altitude_m,view_zenith_deg,sun_zenith_deg,view_sun_azimuth_deg\n")
            for r in grid():
                f.write("%g,%g,%g,%g\n" % r)
        ref = run_sky(a.skyglass, a.reference, queries, os.path.join(d, "ref.csv"))
        test = run_sky(a.skyglass, a.test, queries, os.path.join(d, "test.csv"))
    brightest = {}
    for r in ref:
        key = (r["altitude_m"], r["sun_zenith_deg"])
        brightest[key] = max(brightest.get(key, 0.0), float(r["luminance_cd_m2"]))
    day, night = [], []
    for r, t in zip(ref, test):
        lr, lt = float(r["luminance_cd_m2"]), float(t["luminance_cd_m2"])
        floor = a.floor * brightest[(r["altitude_m"], r["sun_zenith_deg"])]
        e = abs(lt - lr) / max(lr, floor, 1e-30)
        (day if float(r["sun_zenith_deg"]) <= 90 else night).append(e)
    print("sky luminance relative error, test [%s] vs reference [%s], floor %g of the brightest sky per sun:"
          % (a.test, a.reference or "defaults", a.floor))
    print("  all        " + stats(day + night))
    print("  sun up     " + stats(day))
    print("  sun down   " + stats(night))


if __name__ == "__main__":
    sys.exit(main())
