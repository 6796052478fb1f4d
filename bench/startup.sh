#!/usr/bin/env bash
# Whole-process start-up of truelight: `truelight --version` (the loading of the executable and
# its shared libraries, nothing else) and a small `truelight check` (a focused scene at 640x360:
# both renderers, the comparison, the report), timed from outside, the builds given run in turn
# (interleaved, so that the host's noise falls on all of them alike).
#
#   bash bench/startup.sh [BINARY...]     (default: build/apps/truelight)
#
# Environment: VERSION_RUNS (31), CHECK_RUNS (7), SCENE (scenes/focused/cel_bands.json),
# SIZE (640x360). Prints each binary's medians in ms, its shared-library count (ldd), its
# maximum resident set size (/usr/bin/time -v, where installed), and each median's ratio to the
# first binary's. Results and the machine: docs/PERFORMANCE.md, "Start-up".
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
version_runs="${VERSION_RUNS:-31}"
check_runs="${CHECK_RUNS:-7}"
scene="${SCENE:-$root/scenes/focused/cel_bands.json}"
size="${SIZE:-640x360}"
binaries=("$@")
[ ${#binaries[@]} -gt 0 ] || binaries=("$root/build/apps/truelight")
for b in "${binaries[@]}"; do
  [ -x "$b" ] || { echo "startup.sh: $b is not an executable" >&2; exit 2; }
done
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Milliseconds the command takes (stdout and stderr to a log); fails unless it exits 0 or 1
# (check's "the lighting is wrong" is still a full run).
elapsed_ms() {
  local start end status=0
  start=$EPOCHREALTIME
  "$@" > "$work/log" 2>&1 || status=$?
  end=$EPOCHREALTIME
  if [ "$status" -gt 1 ]; then
    echo "startup.sh: '$*' exited $status:" >&2
    tail -5 "$work/log" >&2
    exit 2
  fi
  awk -v s="$start" -v e="$end" 'BEGIN { printf "%.1f\n", (e - s) * 1000 }'
}

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

check_once() {
  rm -rf "$work/out"
  elapsed_ms "$1" check "$scene" --size "$size" --out "$work/out"
}

for ((i = 0; i < version_runs; ++i)); do
  for k in "${!binaries[@]}"; do elapsed_ms "${binaries[$k]}" --version >> "$work/version.$k"; done
done
for ((i = 0; i < check_runs; ++i)); do
  for k in "${!binaries[@]}"; do check_once "${binaries[$k]}" >> "$work/check.$k"; done
done

max_rss_mb() {
  if [ ! -x /usr/bin/time ]; then echo "-"; return; fi
  rm -rf "$work/out"
  /usr/bin/time -v "$@" > /dev/null 2> "$work/time" || true
  awk -F: '/Maximum resident set size/ { printf "%.0f\n", $2 / 1024 }' "$work/time"
}

echo "truelight start-up: --version x $version_runs, check $(basename "$scene") --size $size x $check_runs (medians, interleaved)"
printf '%-44s %8s %12s %10s %12s %10s %5s\n' binary "libs" "--version ms" "RSS MB" "check ms" "RSS MB" ""
first_version="" first_check=""
for k in "${!binaries[@]}"; do
  b="${binaries[$k]}"
  v=$(median < "$work/version.$k")
  c=$(median < "$work/check.$k")
  libs=$(ldd "$b" | wc -l)
  v_rss=$(max_rss_mb "$b" --version)
  c_rss=$(max_rss_mb "$b" check "$scene" --size "$size" --out "$work/out")
  ratio=""
  if [ -z "$first_version" ]; then
    first_version=$v first_check=$c
  else
    ratio=$(awk -v v="$v" -v fv="$first_version" -v c="$c" -v fc="$first_check" \
      'BEGIN { printf "(x%.2f, x%.2f of the first)", v / fv, c / fc }')
  fi
  printf '%-44s %8s %12s %10s %12s %10s %s\n' "$b" "$libs" "$v" "$v_rss" "$c" "$c_rss" "$ratio"
done
