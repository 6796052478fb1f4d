#!/usr/bin/env bash
# The gate against one mutant of tests/mutants/mutants.json (or "correct": the project's shaders).
#   mutant_gate_test.sh TRUELIGHT SOURCE_DIR NAME
# correct: the gate passes the project's suite, every view with a margin of at least 10x under
# each threshold. A mutant: the gate fails (exit 1) on the mutant suite, its worst view at least
# 10x over a threshold (stable error or unstable fraction), and the best candidate of every
# explained diagnosis is the mutant's known mistake (at least one view explained).
set -euo pipefail
truelight=$1 source=$2 name=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
set +e
if [ "$name" = correct ]; then
  "$truelight" gate --out "$out" --no-diagnosis
  code=$?
else
  mapfile -t args < <(python3 - "$source" "$name" <<'PY'
import json, sys
source, name = sys.argv[1:]
m = next(m for m in json.load(open(f"{source}/tests/mutants/mutants.json"))["mutants"] if m["name"] == name)
if "shaders" in m: print("--shaders"); print(f"{source}/tests/mutants/{m['shaders']}")
if "fault" in m: print("--fault"); print(m["fault"])
PY
  )
  "$truelight" gate --suite "$source/tests/suite/mutants.json" --diagnose-limit 1 --out "$out" "${args[@]}"
  code=$?
fi
set -e
if [ "$code" = 3 ]; then
  echo "SKIP: no EGL/OpenGL 4.5 here (exit 3)"
  exit 0
fi
python3 - "$source" "$name" "$out/report.json" "$code" <<'PY'
import json, sys
source, name, report, code = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
r = json.load(open(report))
assert r["schema"] == "truelight-report/3", r["schema"]
# A margin is null where nothing was measured against its limit: as far from failing as can be.
margin = lambda v: float("inf") if v is None else v
t = r["thresholds"]
if name == "correct":
    assert code == 0, f"the gate failed the project's shaders (exit {code})"
    for v in r["views"]:
        assert margin(v["stableMargin"]) >= 10 and margin(v["unstableMargin"]) >= 10, (v["name"], v["stableMargin"], v["unstableMargin"])
    print("correct set: every view passes with margins >= 10x; worst stable margin",
          min(margin(v["stableMargin"]) for v in r["views"]))
    sys.exit(0)
m = next(m for m in json.load(open(f"{source}/tests/mutants/mutants.json"))["mutants"] if m["name"] == name)
if m["expect"] == "pass":
    assert code == 0, f"{name}: a valid shader set, expected exit 0, got {code}"
    models = {v["diagnosis"]["specularModel"] for v in r["views"]}
    assert "Blinn" in models, f"{name}: no view says Blinn ({models})"
    print(f"{name}: passes; specular model Blinn reported on",
          sum(v["diagnosis"]["specularModel"] == "Blinn" for v in r["views"]), "view(s)")
    sys.exit(0)
assert code == 1, f"mutant {name}: expected exit 1 (lighting wrong), got {code}"
# How far over a threshold the worst view is: the stable error or the unstable fraction.
worst = max(max(v["stable"]["max"] / t["stableMaxError"],
                v["unstable"]["fractionOver"] / t["unstableMaxFraction"]) for v in r["views"])
assert worst >= 10, f"mutant {name}: the worst view is only {worst:.3g}x over a threshold"
explained = [v for v in r["views"] if v["diagnosis"]["ran"] and v["diagnosis"]["explained"]]
assert explained, f"mutant {name}: no diagnosis explains a failure"
for v in explained:
    best = v["diagnosis"]["ranked"][0]["name"]
    assert best == m["expect"], f"mutant {name}: {v['name']} diagnosed {best}, expected {m['expect']}"
print(f"mutant {name}: fails, worst view {worst:.0f}x over a threshold; "
      f"diagnosis {m['expect']} on {len(explained)} view(s)")
PY
