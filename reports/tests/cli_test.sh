#!/usr/bin/env bash
# truelight compare and gate on bad input, with reference renders only (no GL needed):
#   cli_test.sh TRUELIGHT SOURCE_DIR
# Two identical renders pass (exit 0) and leave the report; different sizes, a missing or
# unreadable file, an output folder that cannot be made, a suite naming a missing scene and a bad
# --shard each give a message and exit 2, and leave no output folder behind.
set -uo pipefail
truelight=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
expect() {  # expect CODE DESCRIPTION -- COMMAND...
  local want=$1 what=$2
  shift 3
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$work/out.txt" "$work/err.txt"
    failures=$((failures + 1))
  else
    echo "ok: $what (exit $got) $(head -c 200 "$work/err.txt")"
  fi
}
scene=$source/scenes/focused/cel_bands.json
"$truelight" render "$scene" --renderer rt --size 64x36 --out "$work/a" >/dev/null || exit 1
"$truelight" render "$scene" --renderer rt --size 32x36 --out "$work/b" >/dev/null || exit 1
a=$work/a/cel_bands-default-main-rt.exr
b=$work/b/cel_bands-default-main-rt.exr
expect 0 "identical renders pass" -- "$truelight" compare "$a" "$a" --out "$work/same"
for f in report.json junit.xml index.html; do
  [ -f "$work/same/$f" ] || { echo "FAIL: no $f"; failures=$((failures + 1)); }
done
expect 2 "different sizes" -- "$truelight" compare "$a" "$b" --out "$work/sizes"
[ ! -e "$work/sizes" ] || { echo "FAIL: a half-written output folder"; failures=$((failures + 1)); }
expect 2 "a missing file" -- "$truelight" compare "$work/none.exr" "$a" --out "$work/missing"
echo garbage >"$work/garbage.exr"
expect 2 "an unreadable file" -- "$truelight" compare "$work/garbage.exr" "$a" --out "$work/garbage"
expect 2 "an output folder that cannot be made" -- "$truelight" compare "$a" "$a" --out /proc/truelight/out
printf '{"format": "truelight-suite/1", "views": [{"scene": "nowhere.json"}]}' >"$work/suite.json"
expect 2 "a suite naming a missing scene" -- "$truelight" gate --suite "$work/suite.json" --out "$work/gate"
expect 2 "a bad --shard" -- "$truelight" gate --shard 3/2 --out "$work/gate2"
[ "$failures" = 0 ]
