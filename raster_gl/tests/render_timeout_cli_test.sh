#!/usr/bin/env bash
# The render time limit from the outside, with a real endless shader (tests/endless/phong.fs.glsl:
# it never finishes wherever the scene has spots) on the real driver:
#   - `render` stops after --render-timeout (or TRUELIGHT_RENDER_TIMEOUT), exits 2 with "the
#     shaders did not finish in N s", writes nothing and leaves no process behind;
#   - `gate` fails that view and goes on: the next view (no spots) is judged and passes;
#   - a malformed TRUELIGHT_RENDER_TIMEOUT is exit 2 naming the variable.
# A machine where no context can be made skips (exit 77).
# usage: render_timeout_cli_test.sh TRUELIGHT SOURCE_DIR
set -u
truelight=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
spots=$source_dir/scenes/focused/spot_falloff.json
nospots=$source_dir/scenes/focused/glass_stack.json
mkdir -p "$work/endless"
cp "$source_dir"/raster_gl/shaders/*.glsl "$work/endless/"
cp "$source_dir"/raster_gl/tests/endless/phong.fs.glsl "$work/endless/"

"$truelight" render "$nospots" --renderer gl --size 32x18 --out "$work/probe" >"$work/log" 2>&1
rc=$?
if [ $rc -eq 3 ]; then echo "SKIP: no OpenGL context here: $(cat "$work/log")"; exit 77; fi
[ $rc -eq 0 ] || fail "the endless set's control render exited $rc: $(cat "$work/log")"

# No process of the command may outlive it: each runs in its own session, whose members are
# looked for afterwards.
left_behind() { pgrep -s "$1" >/dev/null 2>&1; }

# `render`, limited by the option and by the variable.
for how in option variable; do
  start=$(date +%s%N)
  if [ $how = option ]; then
    setsid "$truelight" render "$spots" --renderer gl --size 320x180 --shaders "$work/endless" \
      --render-timeout 2 --out "$work/out_$how" >"$work/log" 2>&1 &
  else
    TRUELIGHT_RENDER_TIMEOUT=2 setsid "$truelight" render "$spots" --renderer gl --size 320x180 \
      --shaders "$work/endless" --out "$work/out_$how" >"$work/log" 2>&1 &
  fi
  pid=$!
  wait $pid
  rc=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  [ $rc -eq 2 ] || fail "$how: exit $rc, expected 2: $(cat "$work/log")"
  grep -q "the shaders did not finish in 2 s" "$work/log" || fail "$how: message: $(cat "$work/log")"
  # Loading the scene comes first (about a second); a stuck render would take minutes.
  [ $ms -lt 30000 ] || fail "$how: took $ms ms with a 2 s limit"
  [ -z "$(ls -A "$work/out_$how" 2>/dev/null)" ] || fail "$how: files were written"
  sleep 0.2
  ! left_behind $pid || fail "$how: a process of the command is still running: $(pgrep -s $pid -a)"
  echo "render stopped by the $how after $ms ms"
done

TRUELIGHT_RENDER_TIMEOUT=soon "$truelight" render "$nospots" --renderer gl --size 32x18 \
  --out "$work/out_bad" >"$work/log" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "malformed variable: exit $rc, expected 2"
grep -q "TRUELIGHT_RENDER_TIMEOUT='soon'" "$work/log" || fail "malformed variable: $(cat "$work/log")"

# `gate`: the endless view first, then one without spots. The limit leaves the second view (a
# few seconds, shader compilation included) ample time on a loaded machine; the first one would
# take minutes.
cat >"$work/suite.json" <<JSON
{
  "format": "truelight-suite/1",
  "size": "320x180",
  "thresholds": "$source_dir/tests/suite/thresholds.json",
  "views": [
    {"scene": "$spots", "cameras": ["above"]},
    {"scene": "$nospots", "cameras": ["front"]}
  ]
}
JSON
setsid "$truelight" gate --suite "$work/suite.json" --shaders "$work/endless" --render-timeout 30 \
  --no-diagnosis --out "$work/gate" >"$work/log" 2>&1 &
pid=$!
wait $pid
rc=$?
[ $rc -eq 1 ] || fail "gate: exit $rc, expected 1 (one view fails): $(cat "$work/log")"
sleep 0.2
! left_behind $pid || fail "gate: a process of the command is still running"
python3 - "$work/gate/report.json" <<'PY' || fail "gate report: $(cat "$work/log")"
import json, sys
views = json.load(open(sys.argv[1]))["views"]
assert len(views) == 2, f"{len(views)} views in the report, expected 2"
stuck, after = views
assert stuck["name"] == "spot_falloff-default-above" and not stuck["pass"], stuck["name"]
assert "the shaders did not finish in 30 s" in stuck["diagnosis"]["summary"], stuck["diagnosis"]
assert after["name"] == "glass_stack-default-front" and after["pass"], after["name"]
print("gate: the endless view failed with", repr(stuck["diagnosis"]["summary"][:40]),
      "and the next view passed")
PY
echo "PASS"
