#!/usr/bin/python3
"""Draws the accuracy-vs-time figures of docs/accuracy-vs-time.md from `volshadow-bench sweep`
output: per scene, each method's Pareto front (error against ms per frame, log-log) and the
speed-up of min-max (and incremental integration) over the ray march at equal error, for the
error against the same-map reference and against exact visibility. Prints a markdown summary.

    /usr/bin/python3 tools/plots/plot_fronts.py docs/data/sweep --presets docs/data/presets \\
        --images docs/images --summary docs/data/sweep/summary.md

Debian's interpreter (/usr/bin/python3) is the one that sees python3-matplotlib
(tools/setup.sh installs it). The front and ratio computation is pareto.py's.
"""

import argparse
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pareto  # noqa: E402

COLOURS = {"minmax": "tab:blue", "raymarch": "tab:red", "incremental": "tab:green"}
LABELS = {"minmax": "min-max (GPU)", "raymarch": "ray march (GPU)",
          "incremental": "incremental (CPU)"}
METRIC_TITLES = {"error_same_map": "error vs reference on the same shadow map",
                 "error_exact": "error vs reference with exact visibility"}
SUMMARY_TARGETS = (0.05, 0.02, 0.01, 0.005, 0.003)


def percent(x):
    return f"{100.0 * x:.3g}%"


def ratio_cell(slow, fast, target):
    r = pareto.ratio_at(slow, fast, target)
    if r is None:
        return "-"
    return f"{r[1]} {r[0]:.1f}x" if r[1] else f"{r[0]:.1f}x"


def fronts_of(points, metric, time_key):
    return {m: pareto.front(pareto.candidates(points, m, metric), metric, time_key)
            for m in pareto.METHODS}


def log_axes(ax, ticker):
    """Log axes labelled 0.1, 0.2, 0.5, 1, 2, 5, ... rather than in powers of ten."""
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(ticker.NullFormatter())


def draw_scene(plt, ticker, name, points, presets, time_key, out_path):
    fig, axes = plt.subplots(2, 2, figsize=(12, 9.5))
    for row, metric in enumerate(pareto.ERRORS):
        fronts = fronts_of(points, metric, time_key)
        ax = axes[row][0]
        for method in pareto.METHODS:
            cand = pareto.candidates(points, method, metric)
            if not cand:
                continue
            c = COLOURS[method]
            ax.scatter([p[time_key] for p in cand], [100 * p[metric] for p in cand], s=10,
                       color=c, alpha=0.25, linewidths=0)
            fr = fronts[method]
            ax.plot([t for t, _, _ in fr], [100 * e for _, e, _ in fr], "-o", color=c, ms=3.5,
                    label=LABELS[method])
            for p in presets:
                if p["method"] != method:
                    continue
                # The sweep's own point of the same settings when it has one (same run,
                # same load); else the presets run's, hollow (another load: its ms are not
                # comparable with the fronts').
                same = pareto.same_settings(points, p)
                q = same or p
                ax.scatter([q[time_key]], [100 * q[metric]], marker="*", s=130,
                           color=c if same else "none", edgecolors=c if not same else "black",
                           linewidths=0.8, zorder=5)
                ax.annotate(p["knobs"].split(":")[-1][0].upper(),
                            (q[time_key], 100 * q[metric]), textcoords="offset points",
                            xytext=(5, 4), fontsize=8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        log_axes(ax, ticker)
        ax.set_xlabel(f"{'ms per frame' if time_key == 'frame_ms' else 'scattering ms'} at "
                      "512x512 (lavapipe, 2 cores)")
        ax.set_ylabel("relative L1 error, %")
        ax.set_title(f"{name}: Pareto fronts, {METRIC_TITLES[metric]}", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, title="stars: presets D/B/H (hollow: not in the sweep)" if presets else None,
                      title_fontsize=8)

        ax = axes[row][1]
        targets = pareto.targets()
        drawn = False
        for method, style in (("minmax", "-"), ("incremental", "--")):
            curve = pareto.speedup(fronts["raymarch"], fronts[method], targets)
            if not curve:
                continue
            drawn = True
            xs = [100 * e for e, _, _ in curve]
            ys = [r for _, r, _ in curve]
            ax.plot(xs, ys, style, color=COLOURS[method], alpha=0.35)
            exact = [(x, y) for (x, y, (_, _, bound)) in zip(xs, ys, curve) if not bound]
            if exact:
                ax.plot(*zip(*exact), style, color=COLOURS[method], lw=2,
                        label=f"{LABELS[method]} over ray march")
        ax.axhline(1.0, color="black", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        log_axes(ax, ticker)
        ax.set_xlim(10.0, 0.1)
        ax.set_xlabel("error target, % (tighter to the right)")
        ax.set_ylabel("speed-up at equal error (ray march ms / method ms)")
        ax.set_title(f"{name}: speed-up, {METRIC_TITLES[metric]}", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        if drawn and ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, title="faint: a method at its cheapest point (a bound)",
                      title_fontsize=7)
    fig.tight_layout()
    fig.savefig(out_path, dpi=90)
    plt.close(fig)


def knob_table(points, method, knob, column, metric, time_key):
    """The one-knob-at-a-time row of `knob`: value, error, ms (the default included)."""
    rows = [p for p in points if p["method"] == method and
            (knob in p["knobs"].split("+") or p["knobs"].split("+")[0] == "default")]
    rows.sort(key=lambda p: p[column] if p[column] is not None else 0)
    return " | ".join(f"{p[column]:g}: {percent(p[metric])} {p[time_key]:.0f} ms"
                      for p in rows)


def summary(scenes, time_key):
    out = []
    for metric in pareto.ERRORS:
        out.append(f"\n### Speed-up at equal error, {METRIC_TITLES[metric]} ({time_key})\n")
        out.append("| scene | min-max over ray march at 5% / 2% / 1% / 0.5% / 0.3% | incremental over ray "
                   "march at 5% / 2% / 1% / 0.5% / 0.3% | best error reached: min-max / ray march / "
                   "incremental |")
        out.append("| --- | --- | --- | --- |")
        for name, points, _ in scenes:
            fr = fronts_of(points, metric, time_key)
            cells = [" / ".join(ratio_cell(fr["raymarch"], fr[m], t) for t in SUMMARY_TARGETS)
                     for m in ("minmax", "incremental")]
            best = " / ".join(percent(fr[m][-1][1]) if fr[m] else "-" for m in pareto.METHODS)
            out.append(f"| {name} | {cells[0]} | {cells[1]} | {best} |")
    out.append("\n### One knob at a time (same-map error, ms per frame)\n")
    knobs = [("minmax", "slices", "slices"), ("minmax", "columns", "columns"),
             ("minmax", "terms", "terms"), ("minmax", "svd-grid", "svd_grid"),
             ("minmax", "epipole-angle", "epipole_angle"),
             ("minmax", "sample-spacing", "sample_spacing"), ("minmax", "shadow-size", "shadow_size"),
             ("raymarch", "steps", "steps"), ("raymarch", "shadow-size", "shadow_size"),
             ("raymarch", "path", "path")]
    for name, points, _ in scenes:
        out.append(f"\n{name}:\n")
        for method, knob, column in knobs:
            if column == "path":
                rows = [p for p in points if p["method"] == method and p["steps"] == 256 and
                        p["shadow_size"] == pareto.default_shadow_size(points, method) and
                        ("path" in p["knobs"] or p["knobs"].startswith("default"))]
                line = " | ".join(f"{p['path']}: {p[time_key]:.0f} ms" for p in rows)
            else:
                line = knob_table(points, method, knob, column, "error_same_map", time_key)
            if line:
                out.append(f"- {method} {knob}: {line}")
    if any(presets for _, _, presets in scenes):
        out.append("\n### Presets (error same-map / exact, ms per frame)\n")
        out.append("| scene | " + " | ".join(
            f"{m} {q}" for m in pareto.METHODS for q in ("draft", "balanced", "high")) + " |")
        out.append("| --- |" + " --- |" * 9)
        for name, _, presets in scenes:
            cells = []
            for m in pareto.METHODS:
                for q in ("draft", "balanced", "high"):
                    p = next((p for p in presets if p["method"] == m and
                              f"preset:{q}" in p["knobs"].split("+")), None)
                    cells.append("-" if p is None else
                                 f"{percent(p['error_same_map'])} / {percent(p['error_exact'])}, "
                                 f"{p[time_key]:.0f} ms")
            out.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("data", help="folder of the sweep's SCENE.csv files")
    parser.add_argument("--presets", help="folder of a `sweep --presets-only` run's CSV files")
    parser.add_argument("--images", default="docs/images", help="where the PNGs go")
    parser.add_argument("--summary", help="also write the markdown summary to this file")
    parser.add_argument("--time", default="frame_ms", choices=pareto.TIMES,
                        help="the time axis: the whole frame or its scattering passes")
    args = parser.parse_args()

    files = sorted(glob.glob(os.path.join(args.data, "*.csv")))
    if not files:
        sys.exit(f"plot_fronts.py: {args.data}: no .csv files (run volshadow-bench sweep)")
    order = {"colonnade": 0, "window_room": 1, "projector": 2, "canopy": 3, "unshadowed": 4}
    files.sort(key=lambda f: (order.get(os.path.basename(f)[:-4], 99), f))
    scenes = []
    for path in files:
        name = os.path.basename(path)[:-4]
        presets = []
        if args.presets:
            preset_path = os.path.join(args.presets, name + ".csv")
            if os.path.exists(preset_path):
                presets = pareto.read_points(preset_path)
        scenes.append((name, pareto.read_points(path), presets))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker as ticker

    os.makedirs(args.images, exist_ok=True)
    for name, points, presets in scenes:
        out = os.path.join(args.images, f"accuracy-{name}.png")
        draw_scene(plt, ticker, name, points, presets, args.time, out)
        print(f"wrote {out}", file=sys.stderr)
    text = summary(scenes, args.time)
    print(text)
    if args.summary:
        with open(args.summary, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
