#!/usr/bin/env bash
# A symbolic link planted at any name truelight writes, or at a temporary name it could guess
# (the fixed NAME.tmp, .NAME.tmpPID of earlier versions), is never followed (docs/SECURITY.md,
# "Writing files"): `compare` (report files and view files), `render`, `scene export-obj` and
# `sweep` run with such links in their --out, and the file each link names is unchanged. CPU
# only (reference renders). Usage: planted_links_test.sh TRUELIGHT SOURCE_DIR
set -u
truelight=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0 cases=0
victim=$work/victim.txt
echo "precious" >"$victim"
scene=$source/scenes/focused/cel_bands.json

plant() {  # plant DIR NAME...: links to the victim at each name and its guessable temporaries
  local dir=$1
  shift
  mkdir -p "$dir"
  for name in "$@"; do
    for link in "$name" "$name.tmp" ".$name.tmp" ".$name.tmp$$" ".$name.tmp$(($$ + 1))"; do
      ln -sf "$victim" "$dir/$link"
    done
  done
}
intact() {  # intact WHAT: the victim is unchanged
  cases=$((cases + 1))
  if [ "$(cat "$victim")" != "precious" ]; then
    echo "FAIL: $1 wrote through a planted link"
    echo "precious" >"$victim"
    failures=$((failures + 1))
  fi
}

"$truelight" render "$scene" --renderer rt --size 32x18 --out "$work/a" >/dev/null || exit 1
a=$work/a/cel_bands-default-main-rt.exr
plant "$work/render" cel_bands-default-main-rt.exr cel_bands-default-main-rt.png
"$truelight" render "$scene" --renderer rt --size 32x18 --out "$work/render" >/dev/null
intact "render"
plant "$work/compare" report.json junit.xml index.html .truelight-write-probe \
  cel_bands-default-main-rt-vs-cel_bands-default-main-rt.exr \
  cel_bands-default-main-rt-vs-cel_bands-default-main-rt-heat.png
"$truelight" compare "$a" "$a" --out "$work/compare" >/dev/null
intact "compare"
plant "$work/obj" street.obj
"$truelight" scene export-obj "$scene" --out "$work/obj/street.obj"
intact "scene export-obj"
cases=$((cases + 1))
[ -f "$work/obj/street.obj" ] && [ ! -L "$work/obj/street.obj" ] || {
  echo "FAIL: export-obj did not replace the link"; failures=$((failures + 1)); }

# A sweep's folder: links inside an earlier sweep's folder, which the sweep replaces whole (its
# charts.py writes in a fresh staging folder: links there cannot be planted beforehand).
python3 - "$work/sweep.json" "$source/scenes/focused/spot_falloff.json" <<'PY'
import json, sys
json.dump({"format": "truelight-sweep-config/1", "charts": [{
    "name": "shininess", "kind": "stability", "scene": sys.argv[2], "camera": "above",
    "size": [32, 18], "repeats": 1, "referenceSpp": 1,
    "parameter": {"name": "shininess", "values": [1, 10],
                  "patch": {"materials": {"matte": {"shininess": "$value"}}}},
    "methods": [{"name": "rt", "renderer": "rt"}]}]}, open(sys.argv[1], "w"))
PY
"$truelight" sweep "$work/sweep.json" --out "$work/sweep" --quiet >/dev/null 2>&1 || exit 1
plant "$work/sweep" results.json charts.json index.html shininess.svg shininess.png
# Its results.json must stay a sweep's for the folder to be one (a link there is followed when
# read, as any input): its temporaries are linked, not it.
rm "$work/sweep/results.json"
"$truelight" sweep "$work/sweep.json" --out "$work/sweep.old" --quiet >/dev/null 2>&1 || exit 1
cp "$work/sweep.old/results.json" "$work/sweep/results.json"
"$truelight" sweep "$work/sweep.json" --out "$work/sweep" --quiet >/dev/null 2>&1
intact "sweep"
cases=$((cases + 1))
[ ! -L "$work/sweep/results.json" ] && [ -f "$work/sweep/charts.json" ] || {
  echo "FAIL: the sweep's folder was not replaced"; failures=$((failures + 1)); }
echo "planted links: $cases cases, $failures failed"
[ $failures -eq 0 ]
