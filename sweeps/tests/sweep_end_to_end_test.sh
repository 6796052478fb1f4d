#!/usr/bin/env bash
# truelight sweep on sweeps/configs/tiny.json, end to end: exit 0, results.json in the
# truelight-sweep/1 schema with every point measured, and each chart as an SVG that parses as XML
# with its axis labels and a PNG of the expected size; index.html names every chart.
# Usage: sweep_end_to_end_test.sh TRUELIGHT SWEEPS_DIR. Exits 77 (skipped) without EGL.
set -u
truelight=$1
sweeps=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$truelight" sweep "$sweeps/configs/tiny.json" --out "$out" 2>"$out/stderr.txt"
rc=$?
if [ $rc -eq 3 ]; then
  echo "skipped: no EGL context here: $(tail -1 "$out/stderr.txt")"
  exit 77
fi
if [ $rc -ne 0 ]; then
  echo "truelight sweep exited $rc"
  cat "$out/stderr.txt"
  exit 1
fi
python3 "$sweeps/tests/check_sweep_outputs.py" "$out"
