#!/usr/bin/env python3
"""Charts of a `truelight sweep` run: DIR/NAME.svg and DIR/NAME.png per chart, DIR/index.html,
and last DIR/charts.json (truelight-sweep-charts/1: each chart's files and sentence, what
`truelight check|gate --sweep DIR` shows in its report).

usage: charts.py RESULTS_JSON OUT_DIR

Speed-accuracy charts: the time per frame (x) against the error (y: RMS, and the 99th
percentile of the per-pixel error), one marker per method and parameter value, the Pareto front
(no other point both faster and more accurate) drawn as a line and its points ringed.
Stability charts: the parameter (x) against each method's error (y) with the threshold drawn:
with the "gate" metric, the stable pixels' max error and the fraction of unstable pixels over
tolerance, each against the gate's threshold; else the chart's p99 or RMS. The first value
where each method fails is marked; beside it, the time per frame.
Each chart's sentence is the configuration's, followed by what the data says (findings()).
"""
import html
import json
import math
import os
import secrets
import signal
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIGSIZE = (11.0, 4.5)  # inches; at DPI, the PNG is 1100 x 450 pixels
DPI = 100
ERROR_FLOOR = 1e-6  # exact points are drawn here on a log axis
FRACTION_FLOOR = 1e-5  # no unstable pixel over tolerance: drawn here on a log axis
plt.rcParams["svg.fonttype"] = "none"  # text stays text in the SVG


def fmt(value):
    return f"{value:g}"


def duration(ms):
    return f"{ms:.3g} ms" if ms < 1000 else f"{ms / 1000:.3g} s"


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


def judged_metrics(chart):
    """What a stability chart judges: (label, key function, threshold) per error panel."""
    metric = chart["threshold"]["metric"]
    if metric == "gate":
        t = chart["threshold"]
        return [
            (f"stable pixels: max |error|\n(gate: at most {fmt(t['stableMaxError'])})",
             lambda p: p["gate"]["stableMax"], t["stableMaxError"], "stable max", ERROR_FLOOR),
            (f"unstable pixels off by > {fmt(t['unstableTolerance'])}\n(fraction; gate: at most "
             f"{fmt(t['unstableMaxFraction'])})",
             lambda p: p["gate"]["unstableFraction"], t["unstableMaxFraction"],
             "unstable over tolerance", FRACTION_FLOOR),
        ]
    value = chart["threshold"]["value"]
    return [(error_label(chart, metric), lambda p: p["error"][metric], value, metric, ERROR_FLOOR)]


def fails(chart, p):
    """The reasons the point fails its chart's threshold (empty: it passes)."""
    return [(name, key(p), limit) for _, key, limit, name, _ in judged_metrics(chart)
            if key(p) > limit]


def reason(chart, p):
    return ", ".join(f"{name} {value:.2g} > {fmt(limit)}" for name, value, limit in fails(chart, p))


def worst(chart, mine):
    return ", ".join(f"{name} ≤ {max(key(p) for p in mine):.2g}"
                     for _, key, _, name, _ in judged_metrics(chart))


def verdict(chart, method, mine):
    """One clause: where the method starts to fail its chart's threshold, from the data."""
    failing = [p for p in mine if fails(chart, p)]
    if not failing:
        return f"{method} passes at every value ({worst(chart, mine)})"
    first, last = failing[0], failing[-1]
    at = mine.index(first)
    if len(failing) == len(mine):
        return (f"{method} fails at every value (at {fmt(first['parameter'])}: "
                f"{reason(chart, first)}; at {fmt(last['parameter'])}: {reason(chart, last)})")
    if len(failing) == len(mine) - at:
        return (f"{method} passes up to {fmt(mine[at - 1]['parameter'])} and fails from "
                f"{fmt(first['parameter'])} ({reason(chart, first)})")
    if at == 0 and failing == mine[:len(failing)]:
        return (f"{method} fails up to {fmt(last['parameter'])} ({reason(chart, last)}) and "
                f"passes from {fmt(mine[len(failing)]['parameter'])}")
    return (f"{method} fails at {len(failing)} of {len(mine)} values, first at "
            f"{fmt(first['parameter'])} ({reason(chart, first)})")


def first_failure(chart, mine):
    for p in mine:
        if fails(chart, p):
            return p
    return None


def stability(chart, points, axes):
    param = chart["parameter"] or {"name": "point", "unit": "", "log": False}
    panels = judged_metrics(chart)
    methods = [m["name"] for m in chart["methods"]]
    colours = {m: plt.cm.tab10(i % 10) for i, m in enumerate(methods)}
    error_axes, time_axis = axes[:len(panels)], axes[len(panels)]
    all_x, all_t = [], []
    all_y = [[] for _ in panels]
    for method in methods:
        mine = sorted((p for p in points if p["method"] == method), key=lambda p: p["parameter"])
        if not mine:
            continue
        xs = [p["parameter"] for p in mine]
        ts = [p["time"]["median_ms"] for p in mine]
        fail = first_failure(chart, mine)
        for k, (ax, (_, key, limit, _, floor)) in enumerate(zip(error_axes, panels)):
            ys = [max(key(p), floor) for p in mine]
            ax.plot(xs, ys, "o-", color=colours[method], label=method, markersize=4)
            all_y[k] += ys
            if fail is not None and key(fail) > limit:
                y = max(key(fail), floor)
                ax.plot([fail["parameter"]], [y], "X", color=colours[method], markersize=13,
                        markeredgecolor="black")
                ax.annotate(f"{method} fails at {fmt(fail['parameter'])}",
                            (fail["parameter"], y), textcoords="offset points", xytext=(6, -12),
                            fontsize=7, color=colours[method])
        time_axis.plot(xs, ts, "o-", color=colours[method], label=method, markersize=4)
        if param.get("size") and len(xs) > 1:
            # Linear in the pixel count: the time the largest image would predict for the others.
            guide = [ts[-1] * (x / xs[-1]) ** 2 for x in xs]
            time_axis.plot(xs, guide, ":", color=colours[method], linewidth=1,
                           label=f"{method}: ∝ pixel count")
        all_x += xs
        all_t += ts
    unit = f" ({param['unit']})" if param.get("unit") else ""
    for k, (ax, (label, _, limit, name, floor)) in enumerate(zip(error_axes, panels)):
        ax.axhline(limit, color="red", linestyle="--", linewidth=1.2,
                   label=f"threshold ({name} {fmt(limit)})")
        if span_is_large(all_y[k] + [limit]):
            ax.set_yscale("log")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    for ax in axes:
        ax.set_xlabel(f"{param['name']}{unit}")
        if param.get("log") or span_is_large(all_x):
            ax.set_xscale("log")
        ax.grid(True, which="both", alpha=0.3)
    if span_is_large(all_t):
        time_axis.set_yscale("log")
    time_axis.set_ylabel("time per frame (ms, median)")
    time_axis.set_title("time per frame", fontsize=9)
    if param.get("size"):
        time_axis.legend(fontsize=7)


def front_text(front, param, metric):
    def one(f):
        p = f[2]
        label = p["method"] + (f" {param['name']} {fmt(p['parameter'])}"
                               if param and p.get("parameter") is not None else "")
        return f"{label} ({duration(f[0])}, {metric} {p['error'][metric]:.2g})"
    names = [one(f) for f in front]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def findings(chart, points):
    """The data's part of the chart's sentence."""
    mine = measured([p for p in points if p["chart"] == chart["name"]])
    if not mine:
        return "no point was measured"
    param = chart.get("parameter")
    if chart["kind"] == "speed-accuracy":
        xy = [(p["time"]["median_ms"], p["error"]["rms"], p) for p in mine]
        return f"the RMS Pareto front is {front_text(pareto(xy), param, 'rms')}"
    clauses = []
    for method in [m["name"] for m in chart["methods"]]:
        own = sorted((p for p in mine if p["method"] == method), key=lambda p: p["parameter"])
        if not own:
            continue
        clause = verdict(chart, method, own)
        if param and param.get("size") and len(own) > 1:
            pixels = (own[-1]["parameter"] / own[0]["parameter"]) ** 2
            growth = own[-1]["time"]["median_ms"] / own[0]["time"]["median_ms"]
            clause += f"; its time grows ×{growth:.3g} for ×{pixels:.4g} pixels"
        clauses.append(clause)
    return "; ".join(clauses)


def sentence(chart, points):
    """The chart's one sentence: what it shows (the configuration's) and what the data says."""
    what = chart["sentence"].rstrip().rstrip(".")
    return f"{what}: {findings(chart, points)}."


def draw(chart, points, out_dir):
    panels = 2
    if chart["kind"] == "stability":
        panels = len(judged_metrics(chart)) + 1
    fig, axes = plt.subplots(1, panels, figsize=FIGSIZE, dpi=DPI)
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
        with atomic_file(os.path.join(out_dir, f"{chart['name']}.{ext}")) as f:
            fig.savefig(f, format=ext, dpi=DPI)
    plt.close(fig)


class atomic_file:
    """A file written as truelight writes its own (truelight/files/atomic_file.hpp): into a
    temporary of its own beside it, created with O_EXCL and O_NOFOLLOW (a file or a link already
    at that name is never opened) and mode 0600, then given the umask's mode and renamed onto the
    path; an exception removes the temporary."""

    def __init__(self, path):
        self.path = path

    def __enter__(self):
        folder, name = os.path.split(self.path)
        for _ in range(16):
            self.temporary = os.path.join(folder, f".{name[:200]}.{secrets.token_hex(8)}.tmp")
            try:
                fd = os.open(self.temporary,
                             os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC,
                             0o600)
                break
            except FileExistsError:
                continue
        else:
            raise FileExistsError(self.temporary)
        self.file = os.fdopen(fd, "wb")
        return self.file

    def __exit__(self, kind, value, traceback):
        try:
            self.file.close()
            if kind is None:
                os.chmod(self.temporary, 0o666 & ~UMASK)
                os.replace(self.temporary, self.path)
                return False
        finally:
            if os.path.lexists(self.temporary):
                os.unlink(self.temporary)
        return False


def read_umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


UMASK = read_umask()


def write_atomically(path, text):
    with atomic_file(path) as f:
        f.write(text.encode("utf-8"))


def chart_list(results):
    """DIR/charts.json: each chart's files and sentence, what `check/gate --sweep DIR` shows."""
    return {"format": "truelight-sweep-charts/1",
            "complete": bool(results.get("complete")),
            "points": len(results["points"]),
            "started": results.get("started", ""),
            "gl": results.get("gl", ""),
            "charts": [{"name": c["name"], "kind": c["kind"], "title": c["title"],
                        "sentence": sentence(c, results["points"]),
                        "png": c["name"] + ".png", "svg": c["name"] + ".svg"}
                       for c in results["charts"]]}


def write_index(results, charts, out_dir):
    rows = []
    for chart in charts["charts"]:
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
    write_atomically(os.path.join(out_dir, "index.html"), text)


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
    charts = chart_list(results)
    write_index(results, charts, argv[2])
    # Last: a charts.json names only charts whose files are written.
    write_atomically(os.path.join(argv[2], "charts.json"), json.dumps(charts, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    # SIGTERM (truelight ending its children when it is interrupted) unwinds like Ctrl-C, so that
    # the temporary being written is removed.
    signal.signal(signal.SIGTERM, lambda number, frame: sys.exit(128 + number))
    sys.exit(main(sys.argv))
