#!/usr/bin/env python3
"""Checks what `truelight sweep` wrote into DIR (sweep_end_to_end_test.sh): results.json, each
chart's SVG and PNG, charts.json and index.html, and that each chart's sentence says what its
points say (which methods pass everywhere, which fail; the Pareto front)."""
import html
import json
import os
import struct
import sys
import xml.etree.ElementTree as ET

EXPECTED_PNG = (1100, 450)  # charts.py: FIGSIZE at DPI


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def svg_text(path):
    root = ET.parse(path).getroot()  # raises on malformed XML
    return " ".join(t for el in root.iter() for t in [el.text or ""] if t.strip())


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path}: not a PNG")
    return struct.unpack(">II", head[16:24])


def failing(chart, p, thresholds):
    """The chart's criterion, computed here independently of charts.py."""
    metric = chart["threshold"]["metric"]
    if metric == "gate":
        g = p["gate"]
        return (g["stableMax"] > thresholds["stableMaxError"]
                or g["unstableFraction"] > thresholds["unstableMaxFraction"])
    return p["error"][metric] > chart["threshold"]["value"]


def check_sentence(chart, sentence, points, thresholds):
    what = chart["sentence"].rstrip().rstrip(".")
    if not sentence.startswith(what + ": ") or not sentence.endswith("."):
        fail(f"{chart['name']}: sentence {sentence!r} does not start with the configuration's")
    mine = [p for p in points if p["chart"] == chart["name"]]
    if chart["kind"] == "speed-accuracy":
        fastest = min(mine, key=lambda p: p["time"]["median_ms"])  # always on the front
        if "Pareto front" not in sentence or fastest["method"] not in sentence:
            fail(f"{chart['name']}: the sentence does not name the Pareto front: {sentence!r}")
        return
    for method in (m["name"] for m in chart["methods"]):
        own = [p for p in mine if p["method"] == method]
        bad = [p for p in own if failing(chart, p, thresholds)]
        says_passes = f"{method} passes at every value" in sentence
        if bool(bad) == says_passes:
            fail(f"{chart['name']}: {method} fails at {len(bad)} of {len(own)} values, but the "
                 f"sentence says: {sentence!r}")


def main(out):
    with open(os.path.join(out, "results.json"), encoding="utf-8") as f:
        results = json.load(f)
    if results.get("format") != "truelight-sweep/1" or not results.get("complete"):
        fail("results.json: expected a complete truelight-sweep/1 run")
    expected = 0
    for chart in results["charts"]:
        values = len(chart["parameter"]["values"]) if chart["parameter"] else 1
        expected += values * len(chart["methods"])
    points = results["points"]
    if len(points) != expected:
        fail(f"results.json: {len(points)} points, expected {expected}")
    for p in points:
        if "failure" in p:
            fail(f"point failed: {p}")
        t, e = p["time"], p["error"]
        if not (t["median_ms"] > 0 and t["repeats"] >= 1 and e["pixels"] > 0):
            fail(f"point without a time or error: {p}")
        if not (0 <= e["rms"] <= e["max"] and 0 <= e["p99"] <= e["max"]):
            fail(f"inconsistent errors: {p}")
        g = p.get("gate")
        if not g or g["stablePixels"] + g["unstablePixels"] != e["pixels"] or \
                not (0 <= g["unstableFraction"] <= 1) or g["stableMax"] < 0:
            fail(f"point without the gate's judgement: {p}")
    thresholds = results.get("thresholds") or fail("results.json: no thresholds")
    with open(os.path.join(out, "charts.json"), encoding="utf-8") as f:
        listed = json.load(f)
    if listed.get("format") != "truelight-sweep-charts/1" or listed["points"] != len(points):
        fail("charts.json: expected truelight-sweep-charts/1 describing every point")
    sentences = {c["name"]: c["sentence"] for c in listed["charts"]}
    if list(sentences) != [c["name"] for c in results["charts"]]:
        fail("charts.json does not list the charts of results.json")
    with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
        index = f.read()
    for chart in results["charts"]:
        name = chart["name"]
        svg = os.path.join(out, name + ".svg")
        png = os.path.join(out, name + ".png")
        if os.path.getsize(svg) < 5000 or os.path.getsize(png) < 5000:
            fail(f"{name}: chart files too small")
        text = svg_text(svg)
        for label in ("time per frame (ms", "error"):
            if label not in text:
                fail(f"{svg}: no axis label '{label}'")
        if chart["kind"] == "speed-accuracy" and "Pareto front" not in text:
            fail(f"{svg}: no Pareto front in the legend")
        if chart["kind"] == "stability" and "threshold" not in text:
            fail(f"{svg}: no threshold in the legend")
        if png_size(png) != EXPECTED_PNG:
            fail(f"{png}: {png_size(png)}, expected {EXPECTED_PNG}")
        check_sentence(chart, sentences[name], points, thresholds)
        if f'{name}.png' not in index or html.escape(sentences[name]) not in index:
            fail(f"index.html does not show {name} with its sentence")
    print(f"ok: {len(points)} points, {len(results['charts'])} charts")


if __name__ == "__main__":
    main(sys.argv[1])
