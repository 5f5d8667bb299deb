#!/usr/bin/env python3
"""Summarises skyglass-bench CSV output as the Markdown tables of docs/RESULTS.md.

  tools/bench_summary.py frames FRAMES.csv
      Per view: average fps (min-max) of each technique with plain lighting and
      with the atmosphere on each sky path; then per-view ratios (atmosphere over
      plain per technique and sky path, each technique over WBOIT) and their
      medians over the views.
  tools/bench_summary.py quality QUALITY.csv
      Per technique (and lighting / sky path): mean and worst RMSE / RMS, worst
      max-abs / RMS, views with identical 8-bit output, min PSNR, mean and min SSIM.

Only the standard library: it runs wherever the bench runs. Every figure comes
from the CSV given; nothing is typed in by hand.
"""
import csv
import statistics
import sys
from collections import OrderedDict


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def variant(r):
    """'plain', 'atmosphere' (full path) or 'atmosphere fast'."""
    if r["lighting"] == "plain":
        return "plain"
    return "atmosphere" + ("" if r["sky_path"] in ("full", "-") else " " + r["sky_path"])


def ordered(values):
    return list(OrderedDict.fromkeys(values))


def ratio_line(name, ratios):
    if not ratios:
        return None
    return (f"| {name} | {len(ratios)} | {statistics.median(ratios):.2f} | {min(ratios):.2f} | "
            f"{max(ratios):.2f} | {statistics.fmean(ratios):.2f} |")


def frames(rows):
    views = ordered((r["scene"], r["view"]) for r in rows)
    techniques = ordered(r["technique"] for r in rows)
    variants = ordered(variant(r) for r in rows)
    avg = {(r["scene"], r["view"], r["technique"], variant(r)): r for r in rows}
    size = f"{rows[0]['width']}x{rows[0]['height']}"
    for v in variants:
        print(f"\n#### {v}, {size}: average fps (min-max over the timed frames), frame ms\n")
        print("| scene | view | " + " | ".join(techniques) + " |")
        print("|---|---|" + "---|" * len(techniques))
        for s, w in views:
            cells = []
            for t in techniques:
                r = avg.get((s, w, t, v))
                cells.append("-" if r is None else
                             f"{float(r['avg_fps']):.2f} ({float(r['min_fps']):.2f}-{float(r['max_fps']):.2f}), "
                             f"{float(r['avg_ms']):.0f} ms")
            print(f"| {s} | {w} | " + " | ".join(cells) + " |")
    print(f"\n#### Ratios of frame times over the {len(views)} views, {size}\n")
    print("| ratio | views | median | min | max | mean |")
    print("|---|---|---|---|---|---|")
    lines = []
    for t in techniques:
        for v in variants:
            if v == "plain":
                continue
            r = [float(avg[(s, w, t, v)]["avg_ms"]) / float(avg[(s, w, t, "plain")]["avg_ms"])
                 for s, w in views if (s, w, t, v) in avg and (s, w, t, "plain") in avg]
            lines.append(ratio_line(f"{t}: {v} / plain", r))
    for v in variants:
        for t in techniques:
            if t == "wboit":
                continue
            r = [float(avg[(s, w, t, v)]["avg_ms"]) / float(avg[(s, w, "wboit", v)]["avg_ms"])
                 for s, w in views if (s, w, t, v) in avg and (s, w, "wboit", v) in avg]
            lines.append(ratio_line(f"{t} / wboit, {v}", r))
    for line in lines:
        if line:
            print(line)
    # The lighting pass alone (pass medians), plain vs atmosphere.
    def lighting_ms(r):
        for p in r["pass_median_ms"].split(";"):
            name, _, ms = p.strip().rpartition(" ")
            if name == "lighting":
                return float(ms)
        return None
    print(f"\n#### The `lighting` pass alone (median ms of the per-pass frames), {size}\n")
    print("| lighting pass | views x techniques | median ms | min | max |")
    print("|---|---|---|---|---|")
    for v in variants:
        ms = [lighting_ms(r) for r in rows if variant(r) == v and lighting_ms(r) is not None]
        if ms:
            print(f"| {v} | {len(ms)} | {statistics.median(ms):.1f} | {min(ms):.1f} | {max(ms):.1f} |")


def quality(rows):
    groups = ordered((r["technique"], r["lighting"], r["sky_path"]) for r in rows)
    size = f"{rows[0]['width']}x{rows[0]['height']}"
    print(f"\n| technique | lighting | sky path | views | mean RMSE / RMS | worst RMSE / RMS | worst max-abs / RMS | "
          f"identical 8-bit (PSNR inf) | min PSNR dB | mean SSIM | min SSIM |   ({size})")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for t, l, p in groups:
        g = [r for r in rows if (r["technique"], r["lighting"], r["sky_path"]) == (t, l, p)]
        rmse = [float(r["rmse_rel"]) for r in g]
        mx = [float(r["max_abs_rel"]) for r in g]
        psnr = [float(r["psnr_db"]) for r in g]
        ssim = [float(r["ssim"]) for r in g]
        finite = [x for x in psnr if x != float("inf")]
        print(f"| {t} | {l} | {p} | {len(g)} | {statistics.fmean(rmse):.3g} | {max(rmse):.3g} | {max(mx):.3g} | "
              f"{len(psnr) - len(finite)} | {min(finite) if finite else float('inf'):.2f} | "
              f"{statistics.fmean(ssim):.5f} | {min(ssim):.5f} |")


def main(argv):
    if len(argv) != 3 or argv[1] not in ("frames", "quality"):
        print(__doc__, file=sys.stderr)
        return 2
    rows = read(argv[2])
    if not rows:
        print(f"bench_summary: {argv[2]} has no rows", file=sys.stderr)
        return 1
    (frames if argv[1] == "frames" else quality)(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
