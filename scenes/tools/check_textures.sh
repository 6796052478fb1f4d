#!/usr/bin/env bash
# check_textures.sh MAKE_TEXTURES COMMITTED_DIR: regenerates the textures into a temporary folder
# and compares every file with the committed one (idiff: every texel equal).
set -euo pipefail
generator=$1
committed=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$generator" "$tmp"
count=0
while IFS= read -r -d '' file; do
  rel=${file#"$tmp"/}
  if [ ! -f "$committed/$rel" ]; then
    echo "missing committed texture: $committed/$rel (run make_textures $committed)"
    exit 1
  fi
  if ! idiff -q -fail 0 -failpercent 0 -warn 0 "$file" "$committed/$rel" >/dev/null; then
    echo "texture differs from its generator: $committed/$rel"
    idiff -fail 0 "$file" "$committed/$rel" || true
    exit 1
  fi
  count=$((count + 1))
done < <(find "$tmp" -name '*.png' -print0)
[ "$count" -gt 0 ] || { echo "the generator wrote no texture"; exit 1; }
echo "$count textures match their generator"
