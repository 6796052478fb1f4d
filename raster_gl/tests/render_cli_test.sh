#!/usr/bin/env bash
# truelight render --renderer gl from the outside: output files on success; exit 2 with FILE:LINE
# and no output file for broken or missing shaders; a 1x1 mipmapped texture; --msaa rendered or
# refused (exit 3) by the driver's GL_MAX_SAMPLES; exit 3 naming the versions on a driver below
# OpenGL 3.3; exit 3 without EGL. A machine where no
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

# A 1x1 texture with mipmaps: its chain is its level 0 alone.
python3 - "$work/one" <<'PY'
import json, os, struct, sys, zlib
d = sys.argv[1]
os.makedirs(d)
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0))
       + chunk(b"IDAT", zlib.compress(b"\x00\x40\x80\xff")) + chunk(b"IEND", b""))
open(f"{d}/texel.png", "wb").write(png)
json.dump({"format": "truelight-scene/1", "name": "one_texel",
           "meshes": {"plane": {"primitive": "plane", "size": [4, 4]}},
           "textures": {"texel": {"file": "texel.png", "mipmaps": True}},
           "materials": {"m": {"emission": 0, "ambient": 1, "diffuse": 0, "specular": 0, "shininess": 1}},
           "objects": {"plane": {"mesh": "plane", "material": "m", "texture": "texel",
                                 "transform": [{"rotate": {"axis": [1, 0, 0], "degrees": 90}}]}},
           "lights": {"globalAmbient": [1, 1, 1]},
           "cameras": {"front": {"position": [0, 0, 5], "yaw": 0, "pitch": 0, "fovY": 40, "near": 0.1, "far": 100}}},
          open(f"{d}/scene.json", "w"))
PY
"$truelight" render "$work/one/scene.json" --renderer gl --size 32x18 --out "$work/out_one" \
  >"$work/log" 2>&1 || fail "1x1 mipmapped texture: exit $?: $(cat "$work/log")"

# 4x MSAA: rendered where the driver multisamples, else exit 3 naming the limit (softpipe).
"$truelight" render "$scene" --renderer gl --size 64x48 --msaa --out "$work/out_msaa" \
  >"$work/log" 2>&1
rc=$?
if [ $rc -eq 3 ]; then
  grep -q "GL_MAX_SAMPLES" "$work/log" || fail "--msaa refused without the limit: $(cat "$work/log")"
  [ -z "$(ls -A "$work/out_msaa" 2>/dev/null)" ] || fail "--msaa refused: files were written"
else
  [ $rc -eq 0 ] || fail "--msaa: exit $rc: $(cat "$work/log")"
fi

# A driver below 3.3 (Mesa told to offer 3.2): exit 3, naming what was asked and what is offered.
MESA_GL_VERSION_OVERRIDE=3.2 "$truelight" render "$scene" --renderer gl --size 64x48 \
  --out "$work/out_old" >"$work/log" 2>&1
rc=$?
if [ $rc -eq 0 ]; then
  echo "note: the driver ignores MESA_GL_VERSION_OVERRIDE (not Mesa?): version refusal not tried"
else
  [ $rc -eq 3 ] || fail "OpenGL 3.2 driver: exit $rc, expected 3: $(cat "$work/log")"
  grep -q "OpenGL 3.3 core" "$work/log" && grep -q "the driver offers OpenGL 3.2" "$work/log" ||
    fail "OpenGL 3.2 driver: the message names neither version: $(cat "$work/log")"
fi

# No EGL vendor library at all (glvnd finds none): the environment cannot render.
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$truelight" render "$scene" --renderer gl \
  --size 64x48 --out "$work/out_noegl" >"$work/log" 2>&1
rc=$?
[ $rc -eq 3 ] || fail "no EGL: exit $rc, expected 3: $(cat "$work/log")"
[ -z "$(ls -A "$work/out_noegl" 2>/dev/null)" ] || fail "no EGL: files were written"
echo "PASS"
