#!/usr/bin/env bash
# Bad input to every subcommand is exit 2 with a message saying what and where, and leaves nothing
# behind (docs/SECURITY.md): unknown subcommands, options of the other renderer, --shard out of
# range, a size over the memory budget, input files over the size limit or not files, sweeps with
# a missing shader folder, a negative shininess, a patch naming a material the scene lacks, a bad
# scene, and check / gate runs whose rendering fails. Reference renders and CPU checks only: no GL
# needed. Usage: bad_input_test.sh TRUELIGHT SOURCE_DIR
set -u
truelight=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
: >"$work/.out"
: >"$work/.err"
failures=0 cases=0
scene=$source/scenes/focused/spot_falloff.json

# expect CODE PATTERN COMMAND...: the exit code, a line of stderr matching PATTERN (grep -E), and
# no new entry in $work but those the test made itself.
expect() {
  local want=$1 pattern=$2
  shift 2
  local before
  before=$(ls -A "$work" | sort)
  "$@" >"$work/.out" 2>"$work/.err"
  local got=$?
  cases=$((cases + 1))
  local after
  after=$(ls -A "$work" | sort)
  if [ "$got" != "$want" ] || ! grep -qE -- "$pattern" "$work/.err" || [ "$before" != "$after" ]; then
    echo "FAIL: $*"
    echo "  exit $got (expected $want); stderr: $(head -c 400 "$work/.err")"
    [ "$before" != "$after" ] && echo "  left: $(comm -13 <(echo "$before") <(echo "$after"))"
    failures=$((failures + 1))
  fi
}

# Subcommands.
expect 2 "unknown subcommand 'frobnicate'" "$truelight" frobnicate
expect 2 "unknown subcommand 'frobnicate'" "$truelight" frobnicate --help
expect 2 "truelight scene: unknown subcommand 'frob'" "$truelight" scene frob
expect 2 "unknown subcommand 'rendr'" "$truelight" rendr "$scene" --out o

# Options of the other renderer.
for opt in --msaa --stats --no-cel --no-outlines "--shaders $source/raster_gl/shaders" \
  "--spot-angle-units rad"; do
  # shellcheck disable=SC2086
  expect 2 "${opt%% *} is an option of --renderer gl" "$truelight" render "$scene" --renderer rt $opt --out o
done
for opt in "--spp 4" "--hypothesis gouraud" "--threads 2"; do
  # shellcheck disable=SC2086
  expect 2 "${opt%% *} is an option of --renderer rt" "$truelight" render "$scene" --renderer gl $opt --out o
done

# --shard, and suites the gate could pass having checked nothing.
mkdir -p "$work/suite"
suite() {  # suite NAME VIEWS_JSON
  printf '{"format": "truelight-suite/1", "thresholds": "%s", "views": %s}' \
    "$source/tests/suite/thresholds.json" "$2" >"$work/suite/$1"
}
suite three.json "[{\"scene\": \"$scene\", \"cameras\": [\"above\"]}, {\"scene\": \"$source/scenes/focused/cel_bands.json\"}, {\"scene\": \"$source/scenes/focused/view_space.json\", \"cameras\": [\"far\"]}]"
suite twice.json "[{\"scene\": \"$scene\", \"cameras\": [\"above\"]}, {\"scene\": \"$scene\"}]"
suite nocam.json "[{\"scene\": \"$scene\", \"cameras\": [\"nowhere\"]}]"
suite empty.json "[]"
expect 2 "--shard 4/4: .*three.json has 3 views, so shard 4 would check none" \
  "$truelight" gate --suite "$work/suite/three.json" --shard 4/4 --out g
expect 2 "--shard '5/4': expected K/N" "$truelight" gate --suite "$work/suite/three.json" --shard 5/4 --out g
expect 2 "--shard '0/1'" "$truelight" gate --suite "$work/suite/three.json" --shard 0/1 --out g
expect 2 "--shard '1/0'" "$truelight" gate --suite "$work/suite/three.json" --shard 1/0 --out g
expect 2 "twice.json: /views/1: spot_falloff.json default/above is checked by /views/0 already" \
  "$truelight" gate --suite "$work/suite/twice.json" --out g
expect 2 "nocam.json: /views/0/cameras/0: .* has no camera 'nowhere'" \
  "$truelight" gate --suite "$work/suite/nocam.json" --out g
expect 2 "empty.json: /views: expected a non-empty array" "$truelight" gate --suite "$work/suite/empty.json" --out g

# The memory budget, checked before anything is allocated.
expect 2 "render --renderer gl --size 8192x8192: needs about [0-9.]+ GB \([0-9]+ bytes\), over the memory limit of" \
  "$truelight" render "$scene" --renderer gl --size 8192x8192 --out o
expect 2 "check --size 8192x8192: needs about" "$truelight" check "$scene" --size 8192x8192 --out o
expect 2 "gate --size 8192x8192: needs about" "$truelight" gate --suite "$work/suite/three.json" --size 8192x8192 --out g
TRUELIGHT_MEMORY_LIMIT=100M expect 2 "over the memory limit of 0.1 GB \(104857600 bytes" \
  "$truelight" render "$scene" --renderer rt --size 640x360 --out o
TRUELIGHT_MEMORY_LIMIT=lots expect 2 "TRUELIGHT_MEMORY_LIMIT 'lots': expected a byte count" \
  "$truelight" render "$scene" --renderer rt --size 64x36 --out o

# check and gate leave no --out folder when rendering fails.
expect 2 "--shaders .*/none: no such folder" "$truelight" check "$scene" --shaders "$work/none" --size 32x18 --out o
expect 2 "--shaders .*/none: no such folder" "$truelight" gate --suite "$work/suite/three.json" --shaders "$work/none" --out g
expect 2 "no camera 'nowhere'" "$truelight" check "$scene" --camera nowhere --out o

# Input files over the limit, or not files, refused unread.
python3 -c "import json,sys; json.dump({'format': 'truelight-suite/1', 'description': 'x' * (5 << 20), 'views': []}, open(sys.argv[1], 'w'))" "$work/suite/big.json"
expect 2 "big.json: the suite file is [0-9]+ bytes, over the limit of 4194304 bytes" \
  "$truelight" gate --suite "$work/suite/big.json" --out g
expect 2 "/dev/zero: the suite file is a character device" "$truelight" gate --suite /dev/zero --out g
expect 2 "suite: the suite file is a folder" "$truelight" gate --suite "$work/suite" --out g
expect 2 "/dev/zero: the thresholds file is a character device" "$truelight" check "$scene" --thresholds /dev/zero --out o
expect 2 "/dev/zero: the sweep configuration is a character device" "$truelight" sweep /dev/zero --out s
TRUELIGHT_MAX_JSON_BYTES=100 expect 2 "over the limit of 100 bytes" \
  "$truelight" gate --suite "$work/suite/three.json" --out g

# Sweeps: refused before anything is measured, nothing written.
mkdir -p "$work/cfg"
sweep_config() {  # sweep_config NAME PYTHON_EDIT: a valid reference-only config, edited
  python3 - "$work/cfg/$1" "$scene" "$2" <<'PY'
import json, sys
c = {"format": "truelight-sweep-config/1", "charts": [{
    "name": "shininess", "kind": "stability", "scene": sys.argv[2], "camera": "above",
    "size": [32, 18], "repeats": 1, "referenceSpp": 1,
    "parameter": {"name": "shininess", "values": [1, 10, 100],
                  "patch": {"materials": {"matte": {"shininess": "$value"}}}},
    "methods": [{"name": "rt", "renderer": "rt"}]}]}
chart = c["charts"][0]
exec(sys.argv[3])
text = json.dumps(c)
if "DUPLICATE" in text:
    text = text.replace('"DUPLICATE": 1', '"repeats": 1, "repeats": 2')
open(sys.argv[1], "w").write(text)
PY
}
sweep_config ok.json ""
sweep_config shaders.json "chart['methods'].append({'name': 'gl', 'renderer': 'gl', 'shaders': '/nowhere/shaders'})"
sweep_config negative.json "chart['parameter']['values'] = [1, -5, 10]"
sweep_config material.json "chart['parameter']['patch'] = {'materials': {'matt': {'shininess': '\$value'}}}"
sweep_config badscene.json "open(sys.argv[1] + '.scene.json', 'w').write('{\"format\": '); chart['scene'] = sys.argv[1] + '.scene.json'"
sweep_config camera.json "chart['camera'] = 'nowhere'"
sweep_config misspelt.json "chart['refernceSpp'] = chart.pop('referenceSpp')"
sweep_config duplicate.json "chart['DUPLICATE'] = 1"
sweep_config threshold.json "chart['threshold'] = 2"
sweep_config hypothesis.json "chart['methods'][0]['hypothesis'] = 'nonsense'"
sweep_config name.json "chart['name'] = '-rf'"
sweep_config huge.json "chart['parameter'] = {'name': 'size', 'size': True, 'values': [64, 16384]}"
expect 2 "shaders.json: /charts/0/methods/1/shaders: no such folder /nowhere/shaders" \
  "$truelight" sweep "$work/cfg/shaders.json" --out s
expect 2 "negative.json: /charts/0/parameter/values/1: the scene as this point patches it at shininess -5" \
  "$truelight" sweep "$work/cfg/negative.json" --out s
expect 2 "material.json: /charts/0/parameter/patch/materials/matt: the scene has no \"matt\" in /materials \(it has: .*matte" \
  "$truelight" sweep "$work/cfg/material.json" --out s
expect 2 "badscene.json: /charts/0/scene: .*scene.json:1:" "$truelight" sweep "$work/cfg/badscene.json" --out s
expect 2 "camera.json: /charts/0/camera: .* has no camera 'nowhere'" "$truelight" sweep "$work/cfg/camera.json" --out s
expect 2 "misspelt.json: /charts/0/refernceSpp: unknown key \"refernceSpp\" \(did you mean \"referenceSpp\"\?\)" \
  "$truelight" sweep "$work/cfg/misspelt.json" --out s
expect 2 "duplicate.json: /charts/0/repeats: duplicate key" "$truelight" sweep "$work/cfg/duplicate.json" --out s
expect 2 "threshold.json: /charts/0/threshold: expected a number greater than 0 and less than 1" \
  "$truelight" sweep "$work/cfg/threshold.json" --out s
expect 2 "hypothesis.json: /charts/0/methods/0:" "$truelight" sweep "$work/cfg/hypothesis.json" --out s
expect 2 "name.json: /charts/0/name: 1 to 64 letters" "$truelight" sweep "$work/cfg/name.json" --out s
expect 2 "huge.json: /charts/0 at 16384x9216: needs about" "$truelight" sweep "$work/cfg/huge.json" --out s
mkdir -p "$work/mine"
echo "my notes" >"$work/mine/notes.txt"
expect 2 "mine: holds files that are not a sweep's" "$truelight" sweep "$work/cfg/ok.json" --out "$work/mine"
[ "$(cat "$work/mine/notes.txt")" = "my notes" ] || { echo "FAIL: a foreign --out was touched"; failures=$((failures + 1)); }
expect 2 "notes.txt: --out is a file" "$truelight" sweep "$work/cfg/ok.json" --out "$work/mine/notes.txt"
expect 2 "a sweep replaces its --out folder whole; it cannot be the current folder" \
  "$truelight" sweep "$work/cfg/ok.json" --out .

# The estimate covers what a render takes: its peak resident memory, measured, is under it.
if [ -x /usr/bin/time ]; then
  estimate=$(TRUELIGHT_MEMORY_LIMIT=1 "$truelight" render "$scene" --renderer rt --size 512x512 \
    --out o 2>&1 | sed -n 's/.*needs about [0-9.]* GB (\([0-9]*\) bytes).*/\1/p')
  /usr/bin/time -f %M -o "$work/.rss" "$truelight" render "$scene" --renderer rt --size 512x512 \
    --out "$work/.render" >/dev/null 2>&1
  peak=$(($(tail -1 "$work/.rss") * 1024))
  rm -rf "$work/.render"
  cases=$((cases + 1))
  if [ -z "$estimate" ] || [ "$peak" -ge "$estimate" ]; then
    echo "FAIL: render --renderer rt at 512x512 peaked at $peak bytes, over its estimate '$estimate'"
    failures=$((failures + 1))
  fi
fi

echo "bad input: $cases cases, $failures failed"
[ $failures -eq 0 ]
