#!/usr/bin/env python3
"""Checks what `truelight sweep` wrote into DIR (sweep_end_to_end_test.sh)."""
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
        if f'{name}.png' not in index or html.escape(chart["sentence"]) not in index:
            fail(f"index.html does not show {name} with its sentence")
    print(f"ok: {len(points)} points, {len(results['charts'])} charts")


if __name__ == "__main__":
    main(sys.argv[1])
