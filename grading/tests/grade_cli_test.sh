#!/usr/bin/env bash
# `truelight grade` end to end on a small class: a correct shader folder, the same set zipped as a
# Mac user hands it in, a mutant, a set that does not compile, a set whose LightingBlock holds 8
# spots, a zip with a '..' entry and a zip missing two shaders. Then --require, shards and
# --merge (and merges that must be refused), that no temporary folder is left behind, and the
# class summary in headless Chromium: every link and image of the summary and of the pages it
# links opens an existing file, every #anchor an existing element.
#   grade_cli_test.sh TRUELIGHT SOURCE_DIR BUILD_DIR   (exit 77: skipped, no EGL here)
set -uo pipefail
truelight=$1 src=$2 build=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export TMPDIR=$tmp/private   # grade's temporary folders go here: it must be empty at the end
mkdir -p "$TMPDIR"
failures=0 passes=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passes=$((passes + 1)); else echo "FAIL: $name"; failures=$((failures + 1)); fi
}

# A small probe set (absolute paths), so that the class grades in a minute.
cat >"$tmp/probes.json" <<JSON
{"format": "truelight-probes/1", "size": "320x180",
 "thresholds": "$src/tests/suite/thresholds.json",
 "probes": [
  {"name": "sun-diffuse", "scene": "$src/scenes/probes/sun_diffuse.json", "judges": ["E10"], "alsoShows": ["E12"], "isolates": "The sun's diffuse term."},
  {"name": "spot-attenuation", "scene": "$src/scenes/probes/spot_attenuation.json", "judges": ["E11"], "isolates": "The attenuation ramp."},
  {"name": "texture-white", "scene": "$src/scenes/probes/texture_white.json", "judges": ["E15"], "alsoShows": ["E10"], "isolates": "A textured and a white quad."},
  {"name": "street-night", "scene": "$src/scenes/street/street.json", "variant": "night", "camera": "close", "alsoShows": ["E11", "E15"], "isolates": "Nine spots."}
 ]}
JSON

class=$tmp/class
mkdir -p "$class"
cp -r "$src/raster_gl/shaders" "$class/alice"
cp -r "$src/tests/mutants/no-texture" "$class/bob"
cp -r "$src/raster_gl/shaders" "$class/carol"
sed -i 's/void main() {/void main() {\n  undeclaredThing = 1.0;/' "$class/carol/phong.fs.glsl"
mkdir -p "$class/dave"  # LightingBlock with spotLights[8]: the project's set, flattened
for f in "$src"/raster_gl/shaders/*.glsl; do
  "$build/shared_shading/truelight_glsl_flatten" "$f" "$src/shared_shading/glsl" 2>/dev/null \
    | sed 's/SHADING_CONST(int, kMaxSpotLights, 16)/SHADING_CONST(int, kMaxSpotLights, 8)/' \
    >"$class/dave/$(basename "$f")"
done
python3 - "$src" "$class/erin.zip" <<'PY'
import os, sys, zipfile
src, out = sys.argv[1:]
with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
    for f in sorted(os.listdir(f"{src}/raster_gl/shaders")):
        data = open(f"{src}/raster_gl/shaders/{f}", "rb").read()
        z.writestr(f"INF2705_remise_TP2/shaders/{f}", data)
        z.writestr(f"__MACOSX/INF2705_remise_TP2/shaders/._{f}", b"\0\5\26\7junk")
    z.writestr("INF2705_remise_TP2/main.cpp", "int main() {}\n")
    z.writestr("INF2705_remise_TP2/.DS_Store", b"\0\0\0\1Bud1")
PY
cp "$src/grading/fuzz/corpus/dotdot.zip" "$class/frank.zip"
cp "$src/grading/fuzz/corpus/missing_sky.zip" "$class/gwen.zip"
subs=("$class/alice" "$class/bob" "$class/carol" "$class/dave" "$class/erin.zip"
      "$class/frank.zip" "$class/gwen.zip")

"$truelight" grade "${subs[@]}" --probes "$tmp/probes.json" --cache "$tmp/cache" \
  --out "$tmp/all" >"$tmp/all.log" 2>&1
code=$?
if [ "$code" = 3 ]; then
  echo "SKIP: no EGL/OpenGL 4.5 here (exit 3)"
  exit 77
fi
check "a class with ungraded submissions exits 2 (got $code)" test "$code" = 2
check "no temporary folder is left" test -z "$(ls -A "$TMPDIR")"
python3 - "$tmp/all" <<'PY' || failures=$((failures + 1))
import csv, json, re, sys
out = sys.argv[1]
s = json.load(open(f"{out}/summary.json"))
assert s["schema"] == "truelight-grade-summary/1", s["schema"]
rows = {r["name"]: r for r in s["rows"]}
assert list(rows) == ["alice", "bob", "carol", "dave", "erin", "frank", "gwen"], list(rows)
v = lambda name: {c["id"]: c["verdict"] for c in rows[name]["cells"]}
for name in ["alice", "erin"]:
    got = v(name)
    assert [got[i] for i in ["E10", "E11", "E15"]] == ["pass"] * 3, (name, got)
    assert got["E5"] == "cannot judge", got  # no probe of this small set shows it
bob = v("bob")
assert bob["E15"] == "fail" and bob["E10"] == "pass" and bob["E11"] == "pass", bob
bobGrade = json.load(open(f"{out}/bob/grade.json"))
assert any(c["id"] == "E15" and c["cause"] == "no-texture" for c in bobGrade["criteria"]), bobGrade["criteria"]
carol = rows["carol"]
assert carol["graded"] and set(v("carol").values()) == {"fail"}, v("carol")
assert "alice" not in carol["problem"] and "carol/phong.fs.glsl" in carol["problem"], carol["problem"]
line = 1 + next(i for i, l in enumerate(open(f"{out}/../class/carol/phong.fs.glsl")) if "undeclaredThing" in l)
assert f"carol/phong.fs.glsl:{line}: error" in carol["problem"], (line, carol["problem"])
assert "truelight-grade-" not in carol["problem"], carol["problem"]  # no private folder shown
dave = json.load(open(f"{out}/dave/grade.json"))
night = next(p for p in dave["probes"] if p["probe"] == "street-night")
assert night["status"] == "not run" and night["reason"] == "the shaders hold 8 spots, this needs 9", night
assert v("dave")["E11"] == "pass", v("dave")  # the attenuation probe has one spot
assert not rows["frank"]["graded"] and "entry ../../evil.glsl" in rows["frank"]["problem"], rows["frank"]
assert not rows["gwen"]["graded"] and "missing sky.vs.glsl, sky.fs.glsl" in rows["gwen"]["problem"]
lines = list(csv.reader(open(f"{out}/summary.csv")))
assert lines[0][:4] == ["submission", "graded", "problem", "specular"] and len(lines) == 8, lines[0]
assert lines[2][0] == "bob" and lines[2][lines[0].index("E15")] == "fail", lines[2]
erin = json.load(open(f"{out}/erin/grade.json"))
assert erin["folder"] == "INF2705_remise_TP2/shaders", erin["folder"]
print("class: verdicts, reasons and files as expected")
PY

# --require: a student's own CI.
"$truelight" grade "$class/bob" --require E10,E15 --probes "$tmp/probes.json" --cache "$tmp/cache" \
  --out "$tmp/req" >/dev/null 2>&1
check "--require E15 on a set that fails E15 exits 1 (got $?)" test "$?" = 1
"$truelight" grade "$class/bob" --require E10,E11 --probes "$tmp/probes.json" --cache "$tmp/cache" \
  --out "$tmp/req2" >/dev/null 2>&1
check "--require E10,E11 on a set that passes both exits 0 (got $?)" test "$?" = 0
"$truelight" grade "$class/bob" --require E99 --out "$tmp/req3" >/dev/null 2>"$tmp/err"
check "--require E99 is refused (exit $?)" test "$?" = 2
check "... naming the id" grep -q "unknown criterion 'E99'" "$tmp/err"

# Shards and merge: the merged summary is the whole run's.
for k in 1 2 3; do
  "$truelight" grade "${subs[@]}" --shard "$k/3" --probes "$tmp/probes.json" --cache "$tmp/cache" \
    --out "$tmp/shard$k" >/dev/null 2>&1
done
"$truelight" grade --merge "$tmp/shard1" "$tmp/shard2" "$tmp/shard3" --out "$tmp/merged" >/dev/null 2>&1
check "merging ungraded rows exits 2 (got $?)" test "$?" = 2
python3 - "$tmp/all/summary.json" "$tmp/merged/summary.json" "$tmp/shard2/summary.json" <<'PY' || failures=$((failures + 1))
import json, sys
a, m, s2 = (json.load(open(f)) for f in sys.argv[1:])
strip = lambda rows: [(r["name"], r["graded"], [(c["id"], c["verdict"]) for c in r["cells"]]) for r in rows]
assert strip(a["rows"]) == strip(m["rows"]), "the merged summary differs from the whole run's"
assert m["shards"] == [1, 2, 3], m["shards"]
assert [r["name"] for r in s2["rows"]] == ["bob", "erin"], [r["name"] for r in s2["rows"]]
print("shards: 3 shards merge into the whole run's summary")
PY
check "the merged folder holds each submission's report" test -f "$tmp/merged/dave/index.html"
"$truelight" grade --merge "$tmp/shard1" "$tmp/shard1" --out "$tmp/m2" >/dev/null 2>"$tmp/err"
check "a shard given twice is refused (exit $?)" test "$?" = 2
check "... saying so" grep -q "given twice" "$tmp/err"
"$truelight" grade --merge "$tmp/shard1" "$tmp/shard3" --out "$tmp/m3" >/dev/null 2>"$tmp/err"
check "a missing shard is refused" grep -q "shard(s) 2 of 3 missing" "$tmp/err"
"$truelight" grade "${subs[@]:0:2}" --shard 1/2 --probes "$tmp/probes.json" --cache "$tmp/cache" \
  --out "$tmp/other" >/dev/null 2>&1
"$truelight" grade --merge "$tmp/shard1" "$tmp/other" --out "$tmp/m4" >/dev/null 2>"$tmp/err"
check "shards of different runs are refused" grep -q "not shards of one run" "$tmp/err"

# The class summary in headless Chromium: every link, image and anchor resolves.
if [ -x /usr/bin/chromium ]; then
  for out in "$tmp/all" "$tmp/merged"; do
    cp "$src/grading/tests/link_check.html" "$out/link_check.html"
    /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
      --disable-background-networking --disable-component-update --disable-sync \
      --user-data-dir="$(mktemp -d -p "$tmp")" --allow-file-access-from-files \
      --virtual-time-budget=120000 --dump-dom "file://$out/link_check.html" 2>/dev/null \
      | grep -o 'RESULT {.*}' >"$tmp/links.txt"
    python3 - "$tmp/links.txt" "$out" <<'PY' || failures=$((failures + 1))
import json, sys
r = json.loads(open(sys.argv[1]).read()[len("RESULT "):])
assert r["pages"] >= 8 and r["links"] > 50, r
assert not r["broken"], r["broken"][:10]
print(f"chromium: {sys.argv[2]}: {r['links']} links and images on {r['pages']} pages, none broken")
PY
  done
  # The check can fail: a missing crop and a missing anchor are both found.
  rm "$tmp/all/bob/probes/texture-white/texture-white-raster-crop.png"
  sed -i 's/id="probe-sun-diffuse"/id="elsewhere"/' "$tmp/all/alice/index.html"
  /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d -p "$tmp")" --allow-file-access-from-files \
    --virtual-time-budget=120000 --dump-dom "file://$tmp/all/link_check.html" 2>/dev/null \
    | grep -o 'RESULT {.*}' >"$tmp/links.txt"
  check "a broken image is found" grep -q "texture-white-raster-crop.png" "$tmp/links.txt"
  check "a broken anchor is found" grep -q "alice/index.html#probe-sun-diffuse" "$tmp/links.txt"
else
  echo "note: /usr/bin/chromium absent, the summary's links were not checked in a browser"
fi

echo "$passes passed, $failures failed"
[ "$failures" = 0 ]
