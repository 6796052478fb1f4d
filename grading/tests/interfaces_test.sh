#!/usr/bin/env bash
# Student-style shader sets whose interfaces differ from the project's (docs/GRADING.md,
# "Interfaces"), through `truelight gate` and `truelight grade`: patches of
# tests/student_sets/base in tests/student_sets/interfaces/.
#   base             the correct set: the control
#   spots-8          LightingBlock holds spotLights[8]: the 9-spot view cannot be judged, the
#                    others are
#   spots-12         spotLights[12], looped over whole (no nSpotLights): the slots past the
#                    scene's spots must be off
#   renamed          vertex colour vec3 at location 1 (used), instance names on both uniform
#                    blocks and other ones on the in/out blocks, other sampler names, the
#                    normal matrix computed in the shader (no normalMatrix), unused uniforms
#   starter          the course's starter: declarations, main() bodies left for the student to write
#   does-not-compile a misspelt name in phong.fs.glsl
#   interfaces_test.sh TRUELIGHT SOURCE_DIR BUILD_DIR   (exit 77: skipped, no EGL here)
set -uo pipefail
truelight=$1 src=$2 build=$3
sets=$src/tests/student_sets
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export TMPDIR=$tmp/private
mkdir -p "$TMPDIR"
# Renders in this process: these sets judge interfaces, not the render process.
export TRUELIGHT_RENDER_TIMEOUT=0
failures=0 passes=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passes=$((passes + 1)); else echo "FAIL: $name"; failures=$((failures + 1)); fi
}

names=(base spots-8 spots-12 renamed starter does-not-compile)
for name in "${names[@]}"; do
  patches=()
  [ "$name" = base ] || patches=("$sets/interfaces/$name.patch")
  python3 "$sets/apply_patches.py" "$sets/base" "$tmp/class/$name" "${patches[@]}" ||
    { echo "FAIL: cannot make $name"; exit 1; }
done

# The gate: the night street from close (9 spots), two spots from above, the sun's cel bands.
cat >"$tmp/suite.json" <<JSON
{"format": "truelight-suite/1", "description": "9, 2 and no spots", "size": "320x180",
 "thresholds": "$src/tests/suite/thresholds.json",
 "views": [{"scene": "$src/scenes/street/street.json", "variants": ["night"], "cameras": ["close"]},
           {"scene": "$src/scenes/focused/spot_falloff.json", "cameras": ["above"]},
           {"scene": "$src/scenes/focused/cel_bands.json"}]}
JSON
declare -A gateCode
for name in "${names[@]}"; do
  "$truelight" gate --suite "$tmp/suite.json" --shaders "$tmp/class/$name" --no-diagnosis \
    --out "$tmp/gate-$name" >"$tmp/gate-$name.log" 2>&1
  gateCode[$name]=$?
  if [ "${gateCode[$name]}" = 3 ]; then
    echo "SKIP: no EGL/OpenGL here (exit 3)"
    exit 77
  fi
  echo "gate $name: exit ${gateCode[$name]}"
done
for name in base spots-12 renamed; do
  check "gate $name exits 0 (got ${gateCode[$name]}): $(tail -3 "$tmp/gate-$name.log")" \
    test "${gateCode[$name]}" = 0
done
for name in spots-8 starter does-not-compile; do
  check "gate $name exits 1 (got ${gateCode[$name]}): $(tail -3 "$tmp/gate-$name.log")" \
    test "${gateCode[$name]}" = 1
done
python3 - "$tmp" <<'PY' || failures=$((failures + 1))
import json, sys
tmp = sys.argv[1]
report = lambda name: json.load(open(f"{tmp}/gate-{name}/report.json"))
views = lambda name: {v["name"]: v for v in report(name)["views"]}
v = views("spots-8")
assert len(v) == 3, list(v)
night = next(x for n, x in v.items() if "night" in n)
assert not night["pass"] and night["error"] == "cannot judge: the shaders hold 8 spots, this needs 9", night
assert night["errorType"] == "spot-slots", night["errorType"]
others = [x for x in v.values() if x is not night]
assert all(x["pass"] and not x["error"] for x in others), [(x["name"], x["error"]) for x in others]
line = 1 + next(i for i, l in enumerate(open(f"{tmp}/class/does-not-compile/phong.fs.glsl"))
                if "eyeNormale" in l)
broken = views("does-not-compile")
assert len(broken) == 3, list(broken)
for x in broken.values():
    assert not x["pass"] and x["errorType"] == "shader-compile", x
    assert f"phong.fs.glsl:{line}:" in x["errorLog"], (line, x["errorLog"])
starter = views("starter")
assert len(starter) == 3 and not any(x["pass"] for x in starter.values()), starter.keys()
assert not any(x["error"] for x in starter.values()), [x["error"] for x in starter.values()]
print("gate: the 9-spot view cannot be judged, the others are; a broken set fails every view "
      "at its line; the starter fails every view")
PY
grep -q "FAIL .*night.*cannot judge: the shaders hold 8 spots, this needs 9" "$tmp/gate-spots-8.log"
check "gate spots-8 prints the view's FAIL and why: $(cat "$tmp/gate-spots-8.log")" test $? = 0
check "gate renamed prints no note about absent uniforms: $(grep note "$tmp/gate-renamed.log")" \
  test -z "$(grep 'note:.*uniform' "$tmp/gate-renamed.log")"

# grade: a probe per criterion the starter leaves out; street-night (9 spots) alone judges E16.
cat >"$tmp/probes.json" <<JSON
{"format": "truelight-probes/1", "size": "320x180",
 "thresholds": "$src/tests/suite/thresholds.json",
 "probes": [
  {"name": "sun-diffuse", "scene": "$src/scenes/probes/sun_diffuse.json", "judges": ["E10"], "alsoShows": ["E12", "E13"], "isolates": "The sun's diffuse term."},
  {"name": "spot-attenuation", "scene": "$src/scenes/probes/spot_attenuation.json", "judges": ["E11"], "isolates": "The attenuation ramp."},
  {"name": "emission", "scene": "$src/scenes/probes/emission.json", "judges": ["E14"], "alsoShows": ["E17"], "isolates": "Emission alone."},
  {"name": "texture-white", "scene": "$src/scenes/probes/texture_white.json", "judges": ["E15"], "alsoShows": ["E10", "E17"], "isolates": "A textured and a white quad."},
  {"name": "glass-colors", "scene": "$src/scenes/probes/glass_colors.json", "judges": ["E5"], "alsoShows": ["E14"], "isolates": "Glass over known colours."},
  {"name": "outlines", "scene": "$src/scenes/probes/outlines_flat.json", "judges": ["E6"], "alsoShows": ["E7", "E9"], "isolates": "Outlines."},
  {"name": "sky", "scene": "$src/scenes/probes/sky.json", "judges": ["SKY"], "isolates": "The cubemap."},
  {"name": "street-night", "scene": "$src/scenes/street/street.json", "variant": "night", "camera": "close", "judges": ["E16"], "alsoShows": ["E11"], "isolates": "Nine spots."}
 ]}
JSON
subs=()
for name in "${names[@]}"; do subs+=("$tmp/class/$name"); done
"$truelight" grade "${subs[@]}" --probes "$tmp/probes.json" --no-cache --out "$tmp/grade" \
  >"$tmp/grade.log" 2>&1
code=$?
check "grade exits 0: every submission graded (got $code): $(tail -5 "$tmp/grade.log")" \
  test "$code" = 0
check "no temporary folder is left" test -z "$(ls -A "$TMPDIR")"
python3 - "$tmp" <<'PY' || failures=$((failures + 1))
import json, sys
tmp = sys.argv[1]
grade = lambda name: json.load(open(f"{tmp}/grade/{name}/grade.json"))
crit = lambda name: {c["id"]: c for c in grade(name)["criteria"]}
judged = ["E5", "E6", "E10", "E11", "E14", "E15", "E16", "SKY"]
for name in ["base", "spots-12", "renamed"]:
    c = crit(name)
    bad = {i: (c[i]["verdict"], c[i]["reason"]) for i in judged if c[i]["verdict"] != "pass"}
    assert not bad, (name, bad)
c = crit("spots-8")
night = next(p for p in grade("spots-8")["probes"] if p["probe"] == "street-night")
assert night["status"] == "not run" and night["reason"] == "the shaders hold 8 spots, this needs 9", night
assert c["E16"]["verdict"] == "cannot judge", c["E16"]
assert c["E16"]["reason"] == "street-night cannot run: the shaders hold 8 spots, this needs 9", c["E16"]
bad = {i: c[i]["verdict"] for i in judged if i != "E16" and c[i]["verdict"] != "pass"}
assert not bad, bad  # the probes with fewer spots ran and pass
assert any("8 spots" in n for n in c["E11"]["notes"]), c["E11"]
c = crit("starter")
for i, v in c.items():
    if i in ("E7", "E9"):  # the C++ side's stencil and blending: no outline shows them
        assert v["verdict"] != "pass", (i, v)
        continue
    assert v["verdict"] == "fail", (i, v)
for i in ["E5", "E10", "E11", "E12", "E13", "E14", "E15", "E16", "E17", "SKY"]:
    assert c[i]["reason"].startswith("not implemented: "), (i, c[i]["reason"])
assert "LightingBlock" in c["E10"]["reason"] and "sampler2D" in c["E15"]["reason"], c["E10"]
assert "samplerCube" in c["SKY"]["reason"] and "MaterialBlock" in c["E14"]["reason"], c["SKY"]
g = grade("does-not-compile")
line = 1 + next(i for i, l in enumerate(open(f"{tmp}/class/does-not-compile/phong.fs.glsl"))
                if "eyeNormale" in l)
assert all(v["verdict"] == "fail" for v in crit("does-not-compile").values())
where = f"does-not-compile/phong.fs.glsl:{line}:"
assert all(where in v["reason"] for v in crit("does-not-compile").values()), where
for name in ["base", "renamed"]:
    assert grade(name)["specularModel"] == "Phong", grade(name)["specularModel"]
print("grade: spots of any size, renamed interfaces, the starter and a broken set as expected")
PY

echo "$passes checks passed, $failures failed"
[ "$failures" = 0 ]
