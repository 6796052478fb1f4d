#!/usr/bin/env bash
# `truelight compare` on images from outside truelight, written with OpenImageIO's oiiotool the way
# a student gets them: an 8-bit PNG screenshot of a correct render passes against the reference
# (the thresholds allowing half an 8-bit step, said so), one of a wrong render fails; a 16-bit PNG
# is allowed less; an sRGB-encoded PNG passes with --encoding srgb and fails without; a JPEG is
# read; an EXR of plain RGBA is read from its default layer, a check EXR from named layers;
# images of two sizes, a missing layer and --layer on a PNG are exit 2 naming what is wrong, with
# nothing written.
# usage: compare_images_test.sh TRUELIGHT SOURCE_DIR   (exit 77: no OpenGL context here)
set -u
truelight=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
command -v oiiotool >/dev/null || fail "oiiotool is missing (openimageio-tools: scripts/install-deps.sh)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || fail "cannot enter $work"
scene=$source_dir/scenes/focused/spot_falloff.json
view=(--camera above --size 160x90)

"$truelight" render "$scene" --renderer gl "${view[@]}" --out gl >log 2>&1
rc=$?
if [ $rc -eq 3 ]; then echo "SKIP: no OpenGL context here: $(cat log)"; exit 77; fi
[ $rc -eq 0 ] || fail "render gl exited $rc: $(cat log)"
"$truelight" render "$scene" --renderer rt "${view[@]}" --out rt >log 2>&1 || fail "render rt: $(cat log)"
"$truelight" render "$scene" --renderer gl "${view[@]}" --out wrong \
  --shaders "$source_dir/tests/mutants/no-attenuation" >log 2>&1 || fail "render mutant: $(cat log)"
reference=$(ls rt/*-rt.exr)
color=(--ch R=color.R,G=color.G,B=color.B --clamp:min=0:max=1)
oiiotool gl/*-gl.exr "${color[@]}" -d uint8 -o shot.png || fail "oiiotool shot.png"
oiiotool wrong/*-gl.exr "${color[@]}" -d uint8 -o wrong.png || fail "oiiotool wrong.png"
oiiotool gl/*-gl.exr "${color[@]}" -d uint16 -o deep.png || fail "oiiotool deep.png"
oiiotool gl/*-gl.exr "${color[@]}" --colorconvert linear sRGB -d uint8 -o srgb.png ||
  fail "oiiotool srgb.png"
oiiotool gl/*-gl.exr "${color[@]}" -d uint8 --attrib Compression jpeg:100 -o shot.jpg ||
  fail "oiiotool shot.jpg"
oiiotool gl/*-gl.exr --ch R=color.R,G=color.G,B=color.B,A=color.A -o plain.exr ||
  fail "oiiotool plain.exr"
oiiotool shot.png --resize 80x45 -o small.png || fail "oiiotool small.png"
"$truelight" check "$scene" "${view[@]}" --no-diagnosis --out check >log 2>&1 || fail "check: $(cat log)"

# compared NAME EXPECTED_EXIT RASTER REFERENCE [OPTIONS...]: the report in NAME, the log in NAME.log.
compared() {
  local name=$1 expected=$2
  shift 2
  "$truelight" compare "$@" --out "$name" >"$name.log" 2>&1
  local rc=$?
  [ $rc -eq "$expected" ] || fail "$name: compare $* exited $rc, expected $expected: $(cat "$name.log")"
}
# read_as NAME ROLE TEXT [STABLE_LIMIT]: report.json says how ROLE was read and, where given, the
# stable threshold it judged with.
read_as() {
  python3 - "$1/report.json" "$2" "$3" "${4:-}" <<'PY' || fail "$1/report.json: $(head -c 1500 "$1/report.json")"
import json, sys
report, role, text, limit = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3], sys.argv[4]
read = report["views"][0]["provenance"][f"{role}.read"]
assert text in read, f"{role}.read is {read!r}, expected {text!r} in it"
if limit:
    got = report["thresholds"]["stableMaxError"]
    assert abs(got - float(limit)) < 1e-7, f"stable threshold {got}, expected {limit}"
    q = float(report["provenance"]["thresholds.quantization"])
    assert abs(got - q - float(report["provenance"]["thresholds.stableMaxError"])) < 1e-12, \
        f"the widening {q} is not what the threshold grew by"
PY
}

compared shot 0 shot.png "$reference"
grep -q "allow 0.00196078 more" shot.log || fail "shot: the allowance is not said: $(cat shot.log)"
read_as shot raster "8 bits a channel, taken as stored" 0.00296078
read_as shot reference "EXR, layer color"
compared wrong 1 wrong.png "$reference"
compared deep 0 deep.png "$reference"
read_as deep raster "16 bits a channel" 0.00100763
compared srgb 0 srgb.png "$reference" --encoding srgb
read_as srgb raster "decoded from sRGB"
compared srgb-as-stored 1 srgb.png "$reference"
"$truelight" compare shot.jpg "$reference" --out jpeg >jpeg.log 2>&1
[ $? -le 1 ] || fail "jpeg: not judged: $(cat jpeg.log)"
read_as jpeg raster "8 bits a channel"
compared plain 0 plain.exr "$reference"
read_as plain raster "EXR, layer image"
compared layers 0 check/*.exr check/*.exr --raster-layer raster --reference-layer reference
read_as layers raster "EXR, layer raster"

compared sizes 2 small.png "$reference"
grep -q "differ in size: 80x45 against 160x90" sizes.log || fail "sizes: $(cat sizes.log)"
compared missing 2 plain.exr "$reference" --layer nothere
grep -q "no layer 'nothere'.*its layers: image" missing.log || fail "missing: $(cat missing.log)"
compared not-exr 2 shot.png "$reference" --raster-layer raster
grep -q "not an EXR" not-exr.log || fail "not-exr: $(cat not-exr.log)"
mkfifo pipe.png
timeout 60 "$truelight" compare pipe.png "$reference" --out pipe >pipe.log 2>&1
rc=$?
[ $rc -eq 2 ] || fail "pipe: compare of a FIFO exited $rc, expected 2 (124: it waited): $(cat pipe.log)"
grep -q "named pipe" pipe.log || fail "pipe: $(cat pipe.log)"
for d in sizes missing not-exr pipe; do
  [ ! -e "$d" ] || fail "$d: compare exited 2 and left $(ls -A "$d")"
done
echo "compare: 8-bit and 16-bit PNG, sRGB PNG, JPEG, plain and layered EXR judged; the wrong" \
  "screenshot fails; sizes, layers and options refused"
echo PASS
