#!/usr/bin/env bash
# truelight sweep on sweeps/configs/tiny.json, end to end: exit 0, results.json in the
# truelight-sweep/1 schema with every point measured, and each chart as an SVG that parses as XML
# with its axis labels and a PNG of the expected size; index.html names every chart with a
# sentence true to its points; then `check --sweep DIR` shows the charts in its report (images
# loading in headless Chromium), and check/gate refuse a folder without a finished sweep.
# Usage: sweep_end_to_end_test.sh TRUELIGHT SWEEPS_DIR. Exits 77 (skipped) without EGL.
set -u
truelight=$1
sweeps=$2
# The sweep's folder is new (a sweep refuses a folder holding other files): its stderr beside it.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=$work/sweep
"$truelight" sweep "$sweeps/configs/tiny.json" --out "$out" 2>"$work/stderr.txt"
rc=$?
if [ $rc -eq 3 ]; then
  echo "skipped: no EGL context here: $(tail -1 "$work/stderr.txt")"
  exit 77
fi
if [ $rc -ne 0 ]; then
  echo "truelight sweep exited $rc"
  cat "$work/stderr.txt"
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
# once it has measured a point stops after the point being measured, exits 130 and puts in place
# a readable results.json that says it is incomplete.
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
# stderr is a file, not a terminal: plain progress lines, no '\r' frames, one line per tenth of
# the points or 10 s at most (and the last one, "done"): for 120 points, at most 12 + s / 10.
python3 - "$out/long.json" "$out/hundred.json" <<'PY' || exit 1
import json, sys
config = json.load(open(sys.argv[1]))
config["charts"][0]["parameter"]["values"] = config["charts"][0]["parameter"]["values"][:60]
json.dump(config, open(sys.argv[2], "w"))
PY
"$truelight" sweep "$out/hundred.json" --out "$out/hundred" --no-charts 2>"$out/hundred.txt" ||
  { echo "the 120-point sweep failed:"; cat "$out/hundred.txt"; exit 1; }
if grep -q $'\r' "$out/hundred.txt"; then
  echo "a progress bar ('\\r') written to a file:"; cat -A "$out/hundred.txt" | head -5; exit 1
fi
lines=$(grep -c '^sweep: ' "$out/hundred.txt")
points=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['points']))" "$out/hundred/results.json")
seconds=$(python3 -c "import json,sys; print(int(json.load(open(sys.argv[1]))['seconds']))" "$out/hundred/results.json")
most=$((12 + seconds / 10))
if [ "$points" != 120 ] || [ "$lines" -lt 2 ] || [ "$lines" -gt $most ] ||
  ! grep '^sweep: ' "$out/hundred.txt" | tail -1 | grep -q '^sweep: 120/120 .*: done$'; then
  echo "progress in a file: $lines lines for $points points in $seconds s, expected 2..$most ending in done:"
  cat "$out/hundred.txt"; exit 1
fi
echo "progress to a file: $lines plain lines for $points points in $seconds s, no '\\r'"

"$truelight" sweep "$out/long.json" --out "$out/interrupted" --no-charts --quiet \
  2>"$out/interrupted.txt" &
pid=$!
# Measured in a staging folder beside --out (docs/SECURITY.md): interrupted once a point is there.
for _ in $(seq 3000); do
  python3 -c "import glob,json,sys; f=glob.glob(sys.argv[1]); sys.exit(0 if f and json.load(open(f[0]))['points'] else 1)" \
    "$out/.interrupted.staging-*/results.json" 2>/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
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
if grep -q '^sweep: \|sweep \[' "$out/interrupted.txt"; then
  echo "--quiet printed progress:"; head -3 "$out/interrupted.txt"; exit 1
fi

# The check report links the sweep: `check --sweep DIR` copies the charts into the report folder
# and shows each with its sentence under "Speed and accuracy / Stability"; in headless Chromium
# every chart image of the page loads from disk.
scene=$sweeps/../scenes/focused/spot_falloff.json
"$truelight" check "$scene" --camera above --size 64x36 --no-diagnosis --sweep "$out" \
  --out "$out/report" >"$out/check.txt" 2>&1
rc=$?
if [ $rc -ne 0 ]; then
  echo "check --sweep exited $rc, expected 0"
  cat "$out/check.txt"
  exit 1
fi
python3 - "$out" <<'PY' || exit 1
import filecmp, html, json, os, sys
out = sys.argv[1]
charts = json.load(open(os.path.join(out, "charts.json")))["charts"]
page = open(os.path.join(out, "report", "index.html"), encoding="utf-8").read()
assert "<h2>Speed and accuracy / Stability</h2>" in page, "no sweep section in the report"
assert filecmp.cmp(os.path.join(out, "results.json"),
                   os.path.join(out, "report", "sweep", "results.json"), shallow=False)
for c in charts:
    for ext in ("png", "svg"):
        copy = os.path.join(out, "report", "sweep", f"{c['name']}.{ext}")
        assert filecmp.cmp(os.path.join(out, f"{c['name']}.{ext}"), copy, shallow=False), copy
    assert f'src="sweep/{c["name"]}.png"' in page, c["name"]
    assert c["sentence"] in html.unescape(page), c["sentence"]
print(f"ok: the check report shows the sweep's {len(charts)} charts")
PY
if [ -x /usr/bin/chromium ]; then
  python3 - "$out/report" <<'PY' || exit 1
import os, sys
report = sys.argv[1]
page = open(os.path.join(report, "index.html"), encoding="utf-8").read()
probe = ("<script>window.addEventListener('load', () => document.body.setAttribute('data-charts',"
         " [...document.querySelectorAll('#sweep img')].map(i => (i.complete && i.naturalWidth > 0"
         " ? 'loaded:' : 'broken:') + i.getAttribute('src')).join(' ')));</script></body>")
open(os.path.join(report, "probe.html"), "w", encoding="utf-8").write(
    page.replace("</body>", probe))
PY
  /usr/bin/chromium --headless --no-sandbox --disable-gpu --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$out/chromium" --virtual-time-budget=5000 \
    --dump-dom "file://$out/report/probe.html" >"$out/dom.html" 2>/dev/null
  loaded=$(grep -o 'loaded:sweep/[a-z-]*\.png' "$out/dom.html" | sort -u | wc -l)
  expected=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['charts']))" \
    "$out/charts.json")
  if [ "$loaded" -ne "$expected" ] || grep -q 'broken:sweep/' "$out/dom.html"; then
    echo "headless Chromium loaded $loaded of $expected chart images of the report"
    exit 1
  fi
  echo "ok: headless Chromium loads the report's $loaded chart images"
fi

# A folder without a finished sweep (the interrupted one has no charts.json, a missing one
# nothing): exit 2 naming the file, before anything is rendered or written.
"$truelight" check "$scene" --camera above --size 64x36 --sweep "$out/interrupted" \
  --out "$out/report2" >"$out/bad-check.txt" 2>&1
rc=$?
if [ $rc -ne 2 ] || ! grep -q "interrupted/charts.json" "$out/bad-check.txt" ||
  [ -e "$out/report2" ]; then
  echo "check --sweep without charts: exit $rc (expected 2, naming charts.json, nothing written):"
  cat "$out/bad-check.txt"
  exit 1
fi
"$truelight" gate --sweep "$out/none" --out "$out/gate2" >"$out/bad-gate.txt" 2>&1
rc=$?
if [ $rc -ne 2 ] || ! grep -q "none: no such folder" "$out/bad-gate.txt" || [ -e "$out/gate2" ]; then
  echo "gate --sweep of a missing folder: exit $rc (expected 2, nothing written):"
  cat "$out/bad-gate.txt"
  exit 1
fi
echo "ok: check and gate refuse a folder without a sweep (exit 2, nothing written)"
