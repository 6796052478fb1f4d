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
[ $? -eq 0 ] || exit 1

# A bad configuration: exit 2, the file and the JSON pointer named, before anything is rendered.
printf '{"format": "truelight-sweep-config/1", "charts": [{"name": "x", "kind": "sa"}]}' \
  >"$out/bad.json"
"$truelight" sweep "$out/bad.json" --out "$out/bad" 2>"$out/bad.txt"
rc=$?
if [ $rc -ne 2 ] || ! grep -q "bad.json: /charts/0/kind: expected" "$out/bad.txt"; then
  echo "bad configuration: exit $rc, expected 2 naming /charts/0/kind:"
  cat "$out/bad.txt"
  exit 1
fi

# Ctrl-C: a long sweep of quick points (the tiny shininess chart at 2000 values) interrupted
# after a second stops after the point being measured, exits 130 and leaves a readable
# results.json that says it is incomplete.
python3 - "$sweeps/configs/tiny.json" "$out/long.json" <<'PY' || exit 1
import json, os, sys
config = json.load(open(sys.argv[1]))
chart = config["charts"][1]
chart["scene"] = os.path.join(os.path.dirname(sys.argv[1]), chart["scene"])
for method in chart["methods"]:
    if "shaders" in method:
        method["shaders"] = os.path.join(os.path.dirname(sys.argv[1]), method["shaders"])
chart["parameter"]["values"] = [1 + i * 5 for i in range(2000)]
config["charts"] = [chart]
json.dump(config, open(sys.argv[2], "w"))
PY
"$truelight" sweep "$out/long.json" --out "$out/interrupted" --no-charts --quiet \
  2>"$out/interrupted.txt" &
pid=$!
sleep 2
kill -INT "$pid"
wait "$pid"
rc=$?
if [ $rc -ne 130 ]; then
  echo "interrupted sweep exited $rc, expected 130"
  cat "$out/interrupted.txt"
  exit 1
fi
python3 - "$out/interrupted/results.json" <<'PY' || exit 1
import json, sys
r = json.load(open(sys.argv[1]))
assert r["format"] == "truelight-sweep/1" and r["complete"] is False, r.get("complete")
assert all("error" in p and "time" in p for p in r["points"]), "a point without its measurements"
assert len(r["points"]) < 4000, "not interrupted"
print(f"ok: interrupted after {len(r['points'])} points, results.json readable")
PY
