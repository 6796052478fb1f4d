#!/usr/bin/env bash
# Whether two builds' references write the same bytes: renders the check views (the street day
# and night from each camera, every focused scene from each camera, ten hypotheses, --spp, odd
# sizes, one thread and the default) with BUILD_A's and BUILD_B's `truelight`
# and compares every EXR file byte for byte. A change that must not change the output (a split,
# a refactor, a speed-up) is checked with it against a build of the commit before.
# Usage: rt_reference/scripts/compare-builds.sh BUILD_A BUILD_B   (each a folder with apps/truelight)
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BUILD_A BUILD_B" >&2; exit 2; }
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
a=$1 b=$2
for build in "$a" "$b"; do
  [ -x "$build/apps/truelight" ] || { echo "$build/apps/truelight: not built" >&2; exit 2; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
street=scenes/street/street.json
views=(
  "day-overview|$street --camera overview --size 640x360"
  "day-close|$street --camera close --size 320x180"
  "day-street|$street --camera street --size 321x179"
  "day-above|$street --camera above --size 320x180"
  "night-overview|$street --variant night --camera overview --size 640x360"
  "night-close|$street --variant night --camera close --size 320x180 --threads 1"
  "night-street|$street --variant night --camera street --size 320x180"
  "gouraud|$street --camera close --size 320x180 --hypothesis gouraud"
  "observer-world|$street --variant night --camera close --size 320x180 --hypothesis observer-world"
  "no-normal-matrix|scenes/focused/normal_matrix.json --camera side --size 160x120 --hypothesis no-normal-matrix"
  "normalized-per-vertex|scenes/focused/normalization.json --size 160x120 --hypothesis normalized-per-vertex"
  "no-attenuation|$street --variant night --camera street --size 160x90 --hypothesis no-attenuation"
  "stale-texture|$street --camera close --size 160x90 --hypothesis stale-texture"
  "cel-levels|scenes/focused/cel_bands.json --size 160x120 --hypothesis cel-levels-3"
  "no-texture|$street --camera close --size 160x90 --hypothesis no-texture"
  "blinn|$street --variant night --camera close --size 160x90 --hypothesis blinn"
  "spp3|$street --variant night --camera close --size 161x91 --spp 3"
  "glass-spp2|scenes/focused/glass_stack.json --size 160x120 --spp 2"
)
for scene in scenes/focused/*.json; do
  for camera in $(python3 -c "import json,sys; print(' '.join(json.load(open(sys.argv[1]))['cameras']))" "$scene"); do
    views+=("$(basename "$scene" .json)-$camera|$scene --camera $camera --size 203x157")
  done
done
views+=("lod-dense|scenes/focused/texture_lod.json --variant linear-dense --size 320x240")
failed=0 compared=0
for v in "${views[@]}"; do
  name=${v%%|*}
  read -r -a args <<<"${v#*|}"
  for side in a b; do
    build=$a
    [ "$side" = b ] && build=$b
    mkdir -p "$out/$side/$name"
    "$build/apps/truelight" render "${args[@]}" --renderer rt --out "$out/$side/$name" >/dev/null
  done
  for f in "$out/a/$name"/*.exr; do
    compared=$((compared + 1))
    if ! cmp -s "$f" "$out/b/$name/$(basename "$f")"; then
      echo "DIFFERENT: $name ($(basename "$f"))" >&2
      failed=1
    fi
  done
done
echo "$compared EXR files over ${#views[@]} views: $([ $failed = 0 ] && echo 'the same bytes' || echo 'some differ')"
exit "$failed"
