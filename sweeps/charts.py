#!/usr/bin/env python3
"""Charts of a `truelight sweep` run: DIR/NAME.svg and DIR/NAME.png per chart, and DIR/index.html.

usage: charts.py RESULTS_JSON OUT_DIR

Speed-accuracy charts: the time per frame (x) against the error (y: RMS, and the 99th
percentile of the per-pixel error), one marker per method and parameter value, the Pareto front
(no other point both faster and more accurate) drawn as a line and its points ringed.
Stability charts: the parameter (x) against each method's error (y), the threshold drawn, the
first value where each method's error passes it marked; beside it, the time per frame.
"""
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIGSIZE = (11.0, 4.5)  # inches; at DPI, the PNG is 1100 x 450 pixels
DPI = 100
ERROR_FLOOR = 1e-6  # exact points are drawn here on a log axis
plt.rcParams["svg.fonttype"] = "none"  # text stays text in the SVG


def fmt(value):
    return f"{value:g}"


def span_is_large(values):
    positive = [v for v in values if v > 0]
    return len(positive) >= 2 and max(positive) / min(positive) > 20


def pareto(points):
    """The points no other point beats on both time and error (both minimized)."""
    front = []
    best = math.inf
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def measured(points):
    return [p for p in points if "error" in p and "time" in p]


def error_label(chart, metric):
    spp = chart["reference"]["spp"]
    ref = f"the {spp}×{spp}-sample reference" if spp > 1 else "the reference (1 sample)"
    what = "RMS error" if metric == "rms" else "99th percentile of |error|"
    return f"{what} (linear colour, 0–1)\nvs {ref}"


def point_label(chart, p):
    param = chart.get("parameter")
    if not param or p.get("parameter") is None:
        return p["method"]
    return f"{p['method']} {param['name']} {fmt(p['parameter'])}"


def speed_accuracy(chart, points, axes):
    methods = [m["name"] for m in chart["methods"]]
    colours = {m: plt.cm.tab10(i % 10) for i, m in enumerate(methods)}
    for ax, metric in zip(axes, ("rms", "p99")):
        xy = []
        for method in methods:
            mine = [p for p in points if p["method"] == method]
            if not mine:
                continue
            xs = [p["time"]["median_ms"] for p in mine]
            ys = [max(p["error"][metric], ERROR_FLOOR) for p in mine]
            ax.plot(xs, ys, "o-" if len(mine) > 1 else "o", color=colours[method], label=method,
                    markersize=6, linewidth=1)
            if chart.get("parameter"):
                for p, x, y in zip(mine, xs, ys):
                    ax.annotate(fmt(p["parameter"]), (x, y), textcoords="offset points",
                                xytext=(4, 4), fontsize=7, color=colours[method])
            xy += [(x, y, p) for x, y, p in zip(xs, ys, mine)]
        front = pareto(xy)
        if front:
            ax.plot([f[0] for f in front], [f[1] for f in front], "--", color="black",
                    linewidth=1.2, drawstyle="steps-post", label="Pareto front")
            ax.scatter([f[0] for f in front], [f[1] for f in front], s=140, facecolors="none",
                       edgecolors="black", linewidths=1.2, zorder=5)
        if span_is_large([p[0] for p in xy]):
            ax.set_xscale("log")
        if span_is_large([p[1] for p in xy]):
            ax.set_yscale("log")
        ax.set_xlabel("time per frame (ms, median)")
        ax.set_ylabel(error_label(chart, metric))
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)


def failure_point(chart, mine):
    """The first value whose error passes the threshold, and the last below it before."""
    metric = chart["threshold"]["metric"]
    threshold = chart["threshold"]["value"]
    for p in mine:
        if p["error"][metric] > threshold:
            return p
    return None


def stability(chart, points, axes):
    param = chart["parameter"] or {"name": "point", "unit": "", "log": False}
    metric = chart["threshold"]["metric"]
    threshold = chart["threshold"]["value"]
    methods = [m["name"] for m in chart["methods"]]
    colours = {m: plt.cm.tab10(i % 10) for i, m in enumerate(methods)}
    all_x, all_y, all_t = [], [], []
    for method in methods:
        mine = sorted((p for p in points if p["method"] == method), key=lambda p: p["parameter"])
        if not mine:
            continue
        xs = [p["parameter"] for p in mine]
        ys = [max(p["error"][metric], ERROR_FLOOR) for p in mine]
        ts = [p["time"]["median_ms"] for p in mine]
        axes[0].plot(xs, ys, "o-", color=colours[method], label=method, markersize=4)
        axes[1].plot(xs, ts, "o-", color=colours[method], label=method, markersize=4)
        if param.get("size") and len(xs) > 1:
            # Linear in the pixel count: the time the largest image would predict for the others.
            guide = [ts[-1] * (x / xs[-1]) ** 2 for x in xs]
            axes[1].plot(xs, guide, ":", color=colours[method], linewidth=1,
                         label=f"{method}: ∝ pixel count")
        fail = failure_point(chart, mine)
        if fail is not None:
            y = max(fail["error"][metric], ERROR_FLOOR)
            axes[0].plot([fail["parameter"]], [y], "X", color=colours[method], markersize=13,
                         markeredgecolor="black")
            axes[0].annotate(f"{method} fails at {fmt(fail['parameter'])}",
                             (fail["parameter"], y), textcoords="offset points", xytext=(6, -12),
                             fontsize=7, color=colours[method])
        all_x += xs
        all_y += ys
        all_t += ts
    axes[0].axhline(threshold, color="red", linestyle="--", linewidth=1.2,
                    label=f"threshold ({metric} {fmt(threshold)})")
    unit = f" ({param['unit']})" if param.get("unit") else ""
    for ax in axes:
        ax.set_xlabel(f"{param['name']}{unit}")
        if param.get("log") or span_is_large(all_x):
            ax.set_xscale("log")
        ax.grid(True, which="both", alpha=0.3)
    if span_is_large(all_y + [threshold]):
        axes[0].set_yscale("log")
    if span_is_large(all_t):
        axes[1].set_yscale("log")
    axes[0].set_ylabel(error_label(chart, metric))
    axes[1].set_ylabel("time per frame (ms, median)")
    axes[0].legend(fontsize=8)
    axes[1].set_title("time per frame", fontsize=9)
    if param.get("size"):
        axes[1].legend(fontsize=8)


def draw(chart, points, out_dir):
    fig, axes = plt.subplots(1, 2, figsize=FIGSIZE, dpi=DPI)
    mine = measured([p for p in points if p["chart"] == chart["name"]])
    if chart["kind"] == "speed-accuracy":
        speed_accuracy(chart, mine, axes)
    else:
        stability(chart, mine, axes)
    w, h = chart["size"]
    size = "size varied" if (chart.get("parameter") or {}).get("size") else f"{w}×{h}"
    fig.suptitle(f"{chart['title']} — {os.path.basename(chart['scene'])} "
                 f"({chart['variant']}), {size}; errors of exactly 0 drawn at {ERROR_FLOOR:g}",
                 fontsize=10)
    if not mine:
        fig.text(0.5, 0.5, "no point measured", ha="center", fontsize=14)
    fig.tight_layout()
    for ext in ("svg", "png"):
        fig.savefig(os.path.join(out_dir, f"{chart['name']}.{ext}"), dpi=DPI)
    plt.close(fig)


def write_index(results, out_dir):
    rows = []
    for chart in results["charts"]:
        name = html.escape(chart["name"])
        rows.append(
            f'<section><h2>{html.escape(chart["title"])}</h2>'
            f'<p>{html.escape(chart["sentence"])}</p>'
            f'<a href="{name}.svg"><img src="{name}.png" alt="{name}" width="1100"></a></section>')
    failures = [p for p in results["points"] if "failure" in p]
    failed = "".join(
        f"<li>{html.escape(p['chart'])}: {html.escape(p['method'])} at "
        f"{html.escape(str(p.get('parameter')))}: {html.escape(p['failure'])}</li>"
        for p in failures)
    state = "complete" if results.get("complete") else "INCOMPLETE (interrupted or running)"
    body = (f"<h1>truelight sweep</h1><p>{len(results['points'])} points, {state}; started "
            f"{html.escape(results.get('started', ''))}; rasterizer: "
            f"{html.escape(results.get('gl', ''))}. Raw data: "
            f'<a href="results.json">results.json</a>.</p>' + "".join(rows) +
            (f"<h2>Points that failed to render</h2><ul>{failed}</ul>" if failures else ""))
    text = ("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>truelight sweep</title>"
            "<style>body{font-family:sans-serif;max-width:1150px;margin:auto}</style></head>"
            f"<body>{body}</body></html>\n")
    path = os.path.join(out_dir, "index.html")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        results = json.load(f)
    if results.get("format") != "truelight-sweep/1":
        print(f"{argv[1]}: not a truelight-sweep/1 file", file=sys.stderr)
        return 2
    os.makedirs(argv[2], exist_ok=True)
    for chart in results["charts"]:
        draw(chart, results["points"], argv[2])
    write_index(results, argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
