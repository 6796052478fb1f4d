#!/usr/bin/env bash
# Writes texture_corpus/: the texture fuzzer's seeds, small real images written by OpenImageIO's
# oiiotool (as users and the project's tools write them): PNG 8 and 16-bit in every channel
# count, baseline and progressive JPEG, BMP 24 and 32-bit, EXR half and float, scanline and
# tiled, RGB and luminance. Run: bash scenes/fuzz/make_texture_seeds.sh
set -euo pipefail
out="$(cd "$(dirname "$0")" && pwd)/texture_corpus"
mkdir -p "$out"
pattern() {  # pattern CHANNELS: the arguments of a 16x12 gradient with a checker on it
  echo --pattern fill:topleft=0,0.2,0.9,1:topright=1,0.5,0,0.5:bottomleft=0.1,1,0.3,0:bottomright=0.7,0,1,1 \
    16x12 4 --pattern checker:width=4:height=4:color1=0.1,0.1,0.1,1 16x12 4 --add \
    --ch "$(seq -s, 0 $(($1 - 1)))"
}
oiiotool $(pattern 1) -d uint8 -o "$out/grey.png"
oiiotool $(pattern 2) -d uint8 -o "$out/grey_alpha.png"
oiiotool $(pattern 3) -d uint8 -o "$out/rgb.png"
oiiotool $(pattern 4) -d uint8 -o "$out/rgba.png"
oiiotool $(pattern 4) -d uint16 -o "$out/rgba16.png"
oiiotool $(pattern 3) -d uint8 -o "$out/photo.jpg"
oiiotool $(pattern 1) -d uint8 -o "$out/grey.jpg"
oiiotool $(pattern 3) -d uint8 --attrib jpeg:progressive 1 -o "$out/progressive.jpg"
oiiotool $(pattern 3) -d uint8 -o "$out/rgb.bmp"
oiiotool $(pattern 4) -d uint8 -o "$out/rgba.bmp"
oiiotool $(pattern 4) -d half -o "$out/half.exr"
oiiotool $(pattern 3) -d float --compression piz -o "$out/float_piz.exr"
oiiotool $(pattern 4) -d half --tile 8 8 -o "$out/tiled.exr"
oiiotool $(pattern 1) --chnames Y -d half --compression none -o "$out/luminance.exr"
