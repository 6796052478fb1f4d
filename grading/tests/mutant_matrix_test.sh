#!/usr/bin/env bash
# The probe/criterion matrix: graded with the full probe set, each of the project's mutants
# (tests/mutants/mutants.json: shader sets and raster faults) fails exactly the criteria it
# breaks, with its own cause named, and passes every other criterion; the project's set and the
# valid Blinn set pass everything. Where today's diagnosis cannot clear a criterion, the
# exceptions below allow "cannot judge" for it, and only that (docs/GRADING.md lists them).
#   mutant_matrix_test.sh TRUELIGHT SOURCE_DIR GROUP   GROUP: shaders, or a fault mutant's name
# Exit 77: skipped (no EGL here).
set -uo pipefail
truelight=$1 src=$2 group=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=()
mkdir -p "$tmp/class"
cp -r "$src/raster_gl/shaders" "$tmp/class/correct"
if [ "$group" = shaders ]; then
  for m in $(python3 -c "import json,sys; print(' '.join(m['shaders'] for m in json.load(open(sys.argv[1]))['mutants'] if 'shaders' in m))" "$src/tests/mutants/mutants.json"); do
    cp -r "$src/tests/mutants/$m" "$tmp/class/$m"
  done
else
  fault=$(python3 -c "import json,sys; print(next(m['fault'] for m in json.load(open(sys.argv[1]))['mutants'] if m['name'] == sys.argv[2]))" "$src/tests/mutants/mutants.json" "$group")
  args=(--fault "$fault")
fi
"$truelight" grade "$tmp/class"/* --out "$tmp/out" --no-cache "${args[@]}" >"$tmp/log" 2>&1
code=$?
if [ "$code" = 3 ]; then
  echo "SKIP: no EGL/OpenGL 4.5 here (exit 3)"
  exit 77
fi
tail -n 20 "$tmp/log"
[ "$code" = 0 ] || { echo "FAIL: grade exited $code"; exit 1; }
python3 - "$tmp/out/summary.json" "$tmp/out" "$group" <<'PY'
import json, sys
summary, out, group = sys.argv[1:]
# Which criterion each mutant breaks, in the statement's terms (written here, not read from the
# code under test).
breaks = {
    "observer-world": ("E12", "observer-world"), "no-normal-matrix": ("E12", "no-normal-matrix"),
    "normalized-per-vertex": ("E13", "normalized-per-vertex"), "gouraud": ("E10", "gouraud"),
    "no-spot-cutoff": ("E11", "no-spot-cutoff"),
    "opening-angle-radians": ("E11", "opening-angle-radians"),
    "spot-direction-world": ("E12", "spot-direction-world"),
    "no-attenuation": ("E11", "no-attenuation"), "no-cel": ("E10", "no-cel"),
    "cel-levels-3": ("E10", "cel-levels-3"), "no-texture": ("E15", "no-texture"),
    "fault-no-normal-matrix": ("E12", "no-normal-matrix"),
    "fault-lights-ignore-parent": ("E16", "lights-ignore-parent"),
    "fault-stale-material": ("E17", "stale-material"),
    "fault-stale-texture": ("E17", "stale-texture"),
    "fault-glass-unsorted": ("E5", "glass-order"),
    "fault-no-outline-stencil": ("E6", "outline"),
    "correct": (None, None), "valid-blinn": (None, None),
}
# Where today's diagnosis leaves a criterion undecided (docs/GRADING.md, "Where the matrix does
# not hold yet"): (mutant, criterion) pairs that may be "cannot judge" instead of "pass".
known = {
    ("fault-no-outline-stencil", "E7"),
}
rows = json.load(open(summary))["rows"]
problems = []
for r in rows:
    name = r["name"] if group == "shaders" or r["name"] != "correct" else group
    if name not in breaks:
        problems.append(f"{name}: not in the test's table")
        continue
    expected, cause = breaks[name]
    cells = {c["id"]: c for c in r["cells"]}
    failed = sorted(i for i, c in cells.items() if c["verdict"] == "fail")
    if failed != ([expected] if expected else []):
        problems.append(f"{name}: fails {failed}, expected {[expected] if expected else []}")
    for i, c in cells.items():
        if c["verdict"] == "cannot judge" and (name, i) not in known:
            problems.append(f"{name}: {i} cannot judge: {c['reason']}")
    if expected and expected in failed:
        grade = json.load(open(f"{out}/{r['name']}/grade.json"))
        named = next(c["cause"] for c in grade["criteria"] if c["id"] == expected)
        if named != cause:
            problems.append(f"{name}: {expected} fails with cause '{named}', expected '{cause}'")
    if name == "valid-blinn" and r["specularModel"] != "Blinn":
        problems.append(f"valid-blinn: specular model {r['specularModel']}")
    if name == "correct" and r["specularModel"] != "Phong":
        problems.append(f"correct: specular model {r['specularModel']}")
for p in problems:
    print("FAIL:", p)
print(f"{len(rows) - len({p.split(':')[0] for p in problems})} passed, "
      f"{len({p.split(':')[0] for p in problems})} failed")
sys.exit(1 if problems else 0)
PY
