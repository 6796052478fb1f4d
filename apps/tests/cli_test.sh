#!/usr/bin/env bash
# End-to-end checks of the truelight command: help, scene info, and bad input (exit 2 with a
# message that names the file). Usage: cli_test.sh TRUELIGHT SOURCE_DIR
set -uo pipefail
truelight=$1
src=$2
street=$src/scenes/street/street.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0

check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then
    passes=$((passes + 1))
  else
    echo "FAIL: $name"
    failures=$((failures + 1))
  fi
}

# run EXPECTED_CODE ARGS...: runs truelight, keeps stdout/stderr in $tmp/out and $tmp/err.
run() {
  local expected=$1
  shift
  "$truelight" "$@" >"$tmp/out" 2>"$tmp/err"
  local code=$?
  if [ "$code" -ne "$expected" ]; then
    echo "truelight $*: exit $code, expected $expected"
    sed 's/^/  stderr: /' "$tmp/err" | head -5
    return 1
  fi
}

check "help exits 0" run 0 --help
check "help documents the exit codes" grep -qE "^  3 +the environment cannot run truelight" "$tmp/out"
check "help says where the data files are" grep -q "TRUELIGHT_DATA_DIR" "$tmp/out"
# Each subcommand lists the exit codes it can return, and only those.
exit_codes_of() {  # exit_codes_of SUBCOMMAND...: the codes its help lists, on one line
  "$truelight" "$@" --help | sed -n '/^Exit codes:/,/^$/p' | grep -oE '^  [0-9]+' | tr -d ' ' |
    tr '\n' ' '
}
check "check's exit codes" test "$(exit_codes_of check)" = "0 1 2 3 "
check "gate's exit codes" test "$(exit_codes_of gate)" = "0 1 2 3 "
check "compare's exit codes" test "$(exit_codes_of compare)" = "0 1 2 3 "
check "render's exit codes" test "$(exit_codes_of render)" = "0 2 3 "
check "view's exit codes" test "$(exit_codes_of view)" = "0 2 3 "
check "sweep's exit codes" test "$(exit_codes_of sweep)" = "0 2 3 130 "
check "scene info's exit codes" test "$(exit_codes_of scene info)" = "0 2 "
check "scene export-obj's exit codes" test "$(exit_codes_of scene export-obj)" = "0 2 "
check "help lists scene" grep -q "scene" "$tmp/out"
check "scene help" run 0 scene info --help

check "street info" run 0 scene info "$street"
info_day=$(cat "$tmp/out")
check "street has 12 trees" test "$(grep -cE '^ *tree[0-9]+Foliage' <<<"$info_day")" -eq 12
check "street has 6 glass windows" test "$(grep -E '^ *window' <<<"$info_day" | grep -c glass)" -eq 6
check "day has the sun" grep -qi "sun" <<<"$info_day"

check "street night info" run 0 scene info "$street" --variant night
info_night=$(cat "$tmp/out")
check "night has 9 spots" grep -qE "enabled spots: 9" <<<"$info_night"
check "day has 4 spots" grep -qE "enabled spots: 4" <<<"$info_day"
check "night has no sun" grep -qE "sun: off" <<<"$info_night"
# lamp0 stands at x = -40, z = -3.5, turned a quarter about +Y: its spot at lamp-local
# (-2.77, 5.2, 0) is at world (-40, 5.2, -0.73), pointing down.
check "lamp0 spot in world space" grep -qE "lamp0Spot.*position \[-40, 5\.2, -0\.73\], direction \[0, -1, 0\]" <<<"$info_night"

check "missing file exits 2" run 2 scene info "$tmp/nope.json"
check "missing file is named" grep -q "nope.json" "$tmp/err"

printf '{"format": "truelight-scene/1", "name": "x", "meshes": {}, "materials": {}, "objects": {}, "lights": {}, "cameras": {}, "bogus": 1}' >"$tmp/bad.json"
check "unknown key exits 2" run 2 scene info "$tmp/bad.json"
check "unknown key is named with the file" grep -q "bad.json.*bogus" "$tmp/err"

check "unknown variant exits 2" run 2 scene info "$street" --variant dusk
check "unknown variant is named" grep -q "dusk" "$tmp/err"
check "unknown option exits 2" run 2 scene info "$street" --frobnicate

check "export-obj" run 0 scene export-obj "$street" --out "$tmp/street.obj"
# Every triangle of the scene is a face line; the counts agree with scene info's total.
faces=$(grep -c '^f ' "$tmp/street.obj")
check "export-obj writes every triangle" grep -qE "total.* $faces triangles" <<<"$info_day"
check "export-obj into a missing folder exits 2" run 2 scene export-obj "$street" --out "$tmp/no/such/dir.obj"

# An Embree device that cannot be made (a configuration rtcNewDevice refuses) is the
# environment: exit 3 with Embree's message, and nothing written.
embree_refuses() {
  TRUELIGHT_EMBREE_CONFIG=threads=abc "$truelight" render "$src/scenes/focused/outlines.json" \
    --renderer rt --size 16x16 --out "$tmp/embree" >/dev/null 2>"$tmp/err"
  [ $? -eq 3 ] && grep -q 'rtcNewDevice("threads=abc") failed' "$tmp/err" && [ ! -e "$tmp/embree" ]
}
check "an Embree device error exits 3" embree_refuses

for f in "$src"/scenes/focused/*.json; do
  check "focused scene $(basename "$f") loads" run 0 scene info "$f"
done

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
