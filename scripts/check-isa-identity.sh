#!/usr/bin/env bash
# The reference's output must not depend on the instruction set rt_reference was built for
# (TRUELIGHT_RT_ISA; docs/ARCHITECTURE.md): where BUILD's reference is x86-64-v3, builds the
# `truelight` command again for the baseline ISA in BASELINE (Release), renders the same views
# with both and compares the EXR files byte for byte.
# Usage: scripts/check-isa-identity.sh [BUILD] [BASELINE]   (defaults: build, build-baseline)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$TRUELIGHT_ROOT"
build=${1:-build}
baseline=${2:-build-baseline}
isa=$(sed -n 's/^TRUELIGHT_RT_ISA_USED:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
case "$isa" in
  x86-64-v3) ;;
  baseline)
    echo "$build's reference is built for the baseline ISA: nothing to compare"
    exit 0
    ;;
  *)
    echo "$build is not a configured truelight build (no TRUELIGHT_RT_ISA_USED in its cache)" >&2
    exit 2
    ;;
esac
cmake --build "$build" --target truelight >/dev/null  # up to date, as the baseline below
# The baseline is built by BUILD's compilers, so that the instruction set is the one difference.
cc=$(truelight_cached_compiler C "$build") cxx=$(truelight_cached_compiler CXX "$build")
if [ -f "$baseline/CMakeCache.txt" ] &&
  { [ "$(truelight_cached_compiler C "$baseline")" != "$cc" ] ||
    [ "$(truelight_cached_compiler CXX "$baseline")" != "$cxx" ]; }; then
  # Configured by other compilers: built again from scratch, if it is a truelight build folder.
  if ! grep -q '^TRUELIGHT_RT_ISA_USED:' "$baseline/CMakeCache.txt"; then
    echo "$baseline is not a truelight build folder: not removing it" >&2
    exit 2
  fi
  rm -rf "$baseline"
fi
CC=$cc CXX=$cxx TRUELIGHT_TARGETS=truelight truelight_build "$baseline" \
  -DCMAKE_BUILD_TYPE=Release -DTRUELIGHT_RT_ISA=baseline
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
street=scenes/street/street.json
views=(
  "night-overview|$street --variant night --camera overview --size 640x360"
  "day-close-gouraud|$street --camera close --size 320x180 --hypothesis gouraud"
  "night-close-observer|$street --variant night --camera close --size 320x180 --hypothesis observer-world"
  "lod-dense|scenes/focused/texture_lod.json --variant linear-dense --size 320x240"
  "outlines|scenes/focused/outlines.json --size 320x240"
  "glass-spp2|scenes/focused/glass_stack.json --size 160x120 --spp 2"
)
failed=0
for v in "${views[@]}"; do
  name=${v%%|*}
  read -r -a args <<<"${v#*|}"
  mkdir -p "$out/v3/$name" "$out/baseline/$name"
  "$build/apps/truelight" render "${args[@]}" --renderer rt --out "$out/v3/$name" >/dev/null
  "$baseline/apps/truelight" render "${args[@]}" --renderer rt --out "$out/baseline/$name" >/dev/null
  for f in "$out/v3/$name"/*.exr; do
    if cmp -s "$f" "$out/baseline/$name/$(basename "$f")"; then
      echo "same bytes: $name ($(basename "$f"))"
    else
      echo "DIFFERENT: $name ($(basename "$f")): x86-64-v3 and baseline builds disagree" >&2
      failed=1
    fi
  done
done
exit "$failed"
