#!/usr/bin/env bash
# The cost of the render time limit: `truelight render --renderer gl` of one view rendered in a
# render process (the default: fork, a context made in the child, the image sent back through a
# pipe) against the same render in the command's own process (--render-timeout 0), alternated in
# ROUNDS rounds; prints each median wall time, their difference (the cost per GL render: per
# view of a check or gate) and ratio.
# Usage: [ROUNDS=N] scripts/bench-render-process.sh [BUILD_DIR] [SCENE] [SIZE]
#   (defaults: 7 rounds, build, the street by day, 640x360)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
scene=${2:-$root/scenes/street/street.json}
size=${3:-640x360}
rounds=${ROUNDS:-7}
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS must be a whole number >= 1, not '$rounds'" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

run() {  # prints the wall time of one render in ms
  local start end
  start=$(date +%s%N)
  "$build/apps/truelight" render "$scene" --renderer gl --size "$size" --out "$tmp/out" "$@" \
    >/dev/null 2>"$tmp/log" || { cat "$tmp/log" >&2; exit 1; }
  end=$(date +%s%N)
  echo $(((end - start) / 1000000))
}
median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

run >/dev/null  # warm the page cache
: >"$tmp/process"
: >"$tmp/inline"
for ((i = 1; i <= rounds; ++i)); do
  run >>"$tmp/process"
  run --render-timeout 0 >>"$tmp/inline"
done
process=$(median <"$tmp/process")
inline=$(median <"$tmp/inline")
echo "render process: median $process ms ($(tr '\n' ' ' <"$tmp/process")ms)"
echo "same process:   median $inline ms ($(tr '\n' ' ' <"$tmp/inline")ms)"
awk -v p="$process" -v i="$inline" \
  'BEGIN {printf "cost of the render process: %+d ms a render, ratio %.3f\n", p - i, p / i}'
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
