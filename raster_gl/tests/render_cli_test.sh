#!/usr/bin/env bash
# truelight render --renderer gl from the outside: output files on success; exit 2 with FILE:LINE
# and no output file for broken or missing shaders; exit 3 without EGL. A machine where no
# context can be made at all skips (exit 77) instead of failing.
# usage: render_cli_test.sh TRUELIGHT SOURCE_DIR
set -u
truelight=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=$source_dir/scenes/focused/glass_stack.json
fail() { echo "FAIL: $*"; exit 1; }

"$truelight" render "$scene" --renderer gl --size 64x48 --out "$work/ok" --stats >"$work/log" 2>&1
rc=$?
if [ $rc -eq 3 ]; then echo "SKIP: no OpenGL context here: $(cat "$work/log")"; exit 77; fi
[ $rc -eq 0 ] || fail "render exited $rc: $(cat "$work/log")"
ls "$work/ok"/*.exr "$work/ok"/*.png >/dev/null || fail "no EXR or PNG written"
grep -q "state changes: programs" "$work/log" || fail "--stats printed nothing"

# A fragment shader with a syntax error on line 4.
mkdir -p "$work/broken"
cp "$source_dir"/raster_gl/shaders/*.glsl "$work/broken/"
printf '#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(1.0) +;\n}\n' >"$work/broken/phong.fs.glsl"
"$truelight" render "$scene" --renderer gl --size 64x48 --shaders "$work/broken" \
  --out "$work/out_broken" >"$work/log" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "broken shader: exit $rc, expected 2: $(cat "$work/log")"
grep -q "phong.fs.glsl:4" "$work/log" || fail "broken shader: no FILE:LINE in: $(cat "$work/log")"
[ -z "$(ls -A "$work/out_broken" 2>/dev/null)" ] || fail "broken shader: files were written"

# A missing shader file.
mkdir -p "$work/missing"
cp "$source_dir"/raster_gl/shaders/phong.vs.glsl "$work/missing/"
"$truelight" render "$scene" --renderer gl --size 64x48 --shaders "$work/missing" \
  --out "$work/out_missing" >"$work/log" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "missing shader: exit $rc, expected 2"
grep -q "phong.fs.glsl: no such shader file" "$work/log" || fail "missing shader: $(cat "$work/log")"
[ -z "$(ls -A "$work/out_missing" 2>/dev/null)" ] || fail "missing shader: files were written"

# No EGL vendor library at all (glvnd finds none): the environment cannot render.
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$truelight" render "$scene" --renderer gl \
  --size 64x48 --out "$work/out_noegl" >"$work/log" 2>&1
rc=$?
[ $rc -eq 3 ] || fail "no EGL: exit $rc, expected 3: $(cat "$work/log")"
[ -z "$(ls -A "$work/out_noegl" 2>/dev/null)" ] || fail "no EGL: files were written"
echo "PASS"
