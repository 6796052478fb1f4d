#!/usr/bin/env bash
# The gate on one shader set of sets.json, made in the build folder from its base and patches.
#   shader_set_test.sh TRUELIGHT SOURCE_DIR BUILD_DIR NAME
# expect "pass": the gate passes every view of the project's suite (tests/suite/suite.json) and
# of probes.json, and the readings of their views name each of the set's `names`. expect
# HYPOTHESIS: the gate fails the mutant suite (exit 1), its worst view at least 10x over a
# threshold, and every view whose diagnosis explains the failure names HYPOTHESIS first (at least
# one does).
set -euo pipefail
truelight=$1 source=$2 build=$3 name=$4
sets="$source/tests/student_sets"
mapfile -t set < <(python3 - "$sets/sets.json" "$name" <<'PY'
import json, sys
s = next(s for s in json.load(open(sys.argv[1]))["sets"] if s["name"] == sys.argv[2])
print(s["base"]); print(s["expect"]); print(" ".join(s["patches"]))
PY
)
base=${set[0]} expect=${set[1]}
read -r -a patches <<< "${set[2]:-}"
shaders="$build/$name"
python3 "$sets/apply_patches.py" "$sets/$base" "$shaders" "${patches[@]/#/$sets/}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
set +e
# Renders in this process (no render process, no time limit): these sets judge the readings'
# verdicts, and a render process costs 2.7x a gate here (measured: a gate of the base set 54 s
# in-process, 145 s with a process per render, loaded machine). raster_gl.render_timeout_cli and
# the gates of tests/suite test the render process.
export TRUELIGHT_RENDER_TIMEOUT=0
if [ "$expect" = pass ]; then
  "$truelight" gate --shaders "$shaders" --out "$out" --no-diagnosis
  code=$?
  # The probe (probes.json): the one view where the clamping readings draw differently.
  if [ "$code" = 0 ]; then
    "$truelight" gate --suite "$sets/probes.json" --shaders "$shaders" --out "$out/probe" \
      --no-diagnosis
    code=$?
  fi
else
  "$truelight" gate --suite "$source/tests/suite/mutants.json" --shaders "$shaders" \
    --diagnose-limit 1 --out "$out"
  code=$?
fi
set -e
if [ "$code" = 3 ]; then
  echo "SKIP: no EGL/OpenGL here (exit 3)"
  exit 0
fi
python3 - "$sets/sets.json" "$name" "$out/report.json" "$code" <<'PY'
import json, os, sys
sets, name, report, code = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
s = next(s for s in json.load(open(sets))["sets"] if s["name"] == name)
r = json.load(open(report))
t = r["thresholds"]
if s["expect"] == "pass":
    probe = os.path.join(os.path.dirname(report), "probe", "report.json")
    views = r["views"] + (json.load(open(probe))["views"] if os.path.exists(probe) else [])
    failed = [v["name"] for v in views if not v["pass"]]
    assert code == 0 and not failed, f"{name}: an accepted reading, yet exit {code}, failing {failed}"
    assert os.path.exists(probe), f"{name}: the probe wrote no report"
    readings = [v["diagnosis"]["reading"] for v in views]
    for wanted in s["names"]:
        assert any(wanted in reading for reading in readings), \
            f"{name}: no view's reading names {wanted!r}; readings: {sorted(set(readings))}"
    print(f"{name}: passes {len(views)} views (the probe's included); readings name {s['names']}")
    sys.exit(0)
assert code == 1, f"{name}: a deviation from the statement, expected exit 1, got {code}"
worst = max(max(v["stable"]["max"] / t["stableMaxError"],
                v["unstable"]["fractionOver"] / t["unstableMaxFraction"]) for v in r["views"])
assert worst >= 10, f"{name}: the worst view is only {worst:.3g}x over a threshold"
explained = [v for v in r["views"] if v["diagnosis"]["ran"] and v["diagnosis"]["explained"]]
assert explained, f"{name}: no diagnosis explains a failure: " + \
    "; ".join(v["diagnosis"]["summary"] for v in r["views"] if v["diagnosis"]["ran"])
for v in explained:
    best = v["diagnosis"]["ranked"][0]["name"]
    assert best == s["expect"], f"{name}: {v['name']} diagnosed {best}, expected {s['expect']}"
print(f"{name}: fails, worst view {worst:.0f}x over a threshold; diagnosis {s['expect']} on "
      f"{len(explained)} view(s)")
PY
