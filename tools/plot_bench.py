#!/usr/bin/python3
"""Plots skyglass-bench CSV output (Debian python3-matplotlib).

  tools/plot_bench.py frames FRAMES.csv OUT.png [--lighting atmosphere|plain|both]
      A bar chart like the seed paper's Fig. 7: average fps of every scene view
      (groups) per transparency technique (bars), whiskers from min to max fps,
      lines at 30 and 60 fps. Log scale: lavapipe's and a GPU's rates differ by
      orders of magnitude.
  tools/plot_bench.py trade TRADE.csv OUT.png
      Trade-off plots of `skyglass-bench trade`: sky luminance error against
      precompute time, and image RMSE (mean of the two views) against
      per-frame lighting time, one point per LUT setting (the reference, whose
      error is 0 by definition, is left out of the log-scale plot).

Uses /usr/bin/python3 (Debian's, where python3-matplotlib installs) rather than
whatever python3 comes first on PATH.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def panel_of(r):
    """One panel per lighting and sky path: 'plain', 'atmosphere', 'atmosphere (fast)'."""
    if r["lighting"] == "plain" or r["sky_path"] in ("full", "-"):
        return r["lighting"]
    return f"{r['lighting']} ({r['sky_path']})"


def plot_frames(rows, out, lighting):
    wanted = ["plain", "atmosphere"] if lighting == "both" else [lighting]
    modes = list(dict.fromkeys(panel_of(r) for r in rows if r["lighting"] in wanted)) or wanted
    fig, axes = plt.subplots(len(modes), 1, figsize=(14, 4.8 * len(modes)), squeeze=False)
    for ax, mode in zip(axes[:, 0], modes):
        sel = [r for r in rows if panel_of(r) == mode]
        if not sel:
            ax.set_title(f"no {mode} rows")
            continue
        views = list(dict.fromkeys(f"{r['scene']}:{r['view']}" for r in sel))
        techniques = list(dict.fromkeys(r["technique"] for r in sel))
        width = 0.8 / len(techniques)
        for t_index, technique in enumerate(techniques):
            xs, avg, lo, hi = [], [], [], []
            for v_index, view in enumerate(views):
                for r in sel:
                    if f"{r['scene']}:{r['view']}" == view and r["technique"] == technique:
                        a, mn, mx = float(r["avg_fps"]), float(r["min_fps"]), float(r["max_fps"])
                        xs.append(v_index + (t_index - (len(techniques) - 1) / 2) * width)
                        avg.append(a)
                        lo.append(a - mn)
                        hi.append(mx - a)
            ax.bar(xs, avg, width, yerr=[lo, hi], capsize=2, label=technique)
        for fps, style in ((30, "--"), (60, ":")):
            ax.axhline(fps, color="black", linestyle=style, linewidth=1)
            ax.text(len(views) - 0.5, fps * 1.05, f"{fps} fps", ha="right", fontsize=8)
        ax.set_yscale("log")
        ax.set_xticks(range(len(views)))
        ax.set_xticklabels(views, rotation=45, ha="right", fontsize=8)
        ax.set_ylabel("frames per second (avg, min-max)")
        r0 = sel[0]
        ax.set_title(f"{mode}, {r0['width']}x{r0['height']}, {r0['frames']} timed frames per bar")
        ax.legend(fontsize=8, ncol=len(techniques))
        ax.grid(axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def plot_trade(rows, out):
    views = [k for k in rows[0].keys() if k.startswith("rmse_rel_")]
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 5))
    markers = {"fp16": "o", "fp32": "s"}
    for r in rows:
        if "(reference)" in r["size"]:
            continue
        preset = "" if r.get("preset", "default") == "default" else f"{r['preset']} "
        label = f"{preset}{r['size']} o{r['orders']} {r['format']}"
        m = markers.get(r["format"], "^")
        sky = float(r["sky_rel_err_mean"])
        img = sum(float(r[v]) for v in views) / len(views)
        a.scatter(float(r["precompute_ms"]), sky, marker=m)
        a.annotate(label, (float(r["precompute_ms"]), sky), fontsize=7, xytext=(3, 3), textcoords="offset points")
        b.scatter(float(r["lighting_ms"]), img, marker=m)
        b.annotate(label, (float(r["lighting_ms"]), img), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ref = next((r for r in rows if "(reference)" in r["size"]), None)
    title = f" (vs {ref['size'].replace(' (reference)', '')} {ref['format']} o{ref['orders']})" if ref else ""
    a.set(xscale="log", yscale="log", xlabel="precompute ms", ylabel="mean relative sky luminance error",
          title="sky error vs precompute time" + title)
    b.set(yscale="log", xlabel="lighting pass ms (median)", ylabel="image RMSE / RMS (mean of " + ", ".join(
        v[len("rmse_rel_"):] for v in views) + ")", title="image error vs per-frame lighting time")
    for ax in (a, b):
        ax.grid(which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main(argv):
    if len(argv) < 4 or argv[1] not in ("frames", "trade"):
        print(__doc__, file=sys.stderr)
        return 2
    rows = read(argv[2])
    if not rows:
        print(f"plot_bench: {argv[2]} has no rows", file=sys.stderr)
        return 1
    if argv[1] == "frames":
        lighting = "both"
        if len(argv) > 5 and argv[4] == "--lighting":
            lighting = argv[5]
        plot_frames(rows, argv[3], lighting)
    else:
        plot_trade(rows, argv[3])
    print(f"plot_bench: wrote {argv[3]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
