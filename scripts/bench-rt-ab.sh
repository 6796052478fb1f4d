#!/usr/bin/env bash
# Interleaved A/B benchmark of the reference's shaded frame: two builds of bench/rt_reference_bench
# run in turn, ROUNDS rounds of 3 repetitions each, in one command, so that the host's drift hits
# both alike. Prints each round's medians and, per build, the median and the minimum over the
# rounds, and the ratio B / A of the medians.
# Usage: [ROUNDS=N] [TRUELIGHT_THREADS=T] [FILTER=REGEX] scripts/bench-rt-ab.sh BUILD_A BUILD_B
#   (defaults: 8 rounds, 2 threads, BM_ReferenceFrameReused)
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BUILD_A BUILD_B" >&2; exit 2; }
a=$1 b=$2
rounds=${ROUNDS:-8}
threads=${TRUELIGHT_THREADS:-2}
filter=${FILTER:-BM_ReferenceFrameReused}
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS must be a whole number >= 1, not '$rounds'" >&2; exit 2; }
for build in "$a" "$b"; do
  [ -x "$build/bench/rt_reference_bench" ] || { echo "$build/bench/rt_reference_bench: not built" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for ((r = 1; r <= rounds; r++)); do
  for side in a b; do
    build=$a
    [ "$side" = b ] && build=$b
    TRUELIGHT_THREADS=$threads "$build/bench/rt_reference_bench" --benchmark_filter="^$filter(/|$)" \
      --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
      --benchmark_out="$tmp/$side$r.json" >/dev/null 2>"$tmp/$side$r.err" || {
      cat "$tmp/$side$r.err" >&2
      exit 1
    }
  done
done
python3 - "$tmp" "$rounds" "$a" "$b" <<'PY'
import json, statistics, sys
tmp, rounds, names = sys.argv[1], int(sys.argv[2]), sys.argv[3:5]
def median_of(path):
    runs = json.load(open(path))["benchmarks"]
    return next(r["real_time"] for r in runs if r.get("aggregate_name") == "median")
medians = {s: [median_of(f"{tmp}/{s}{r}.json") for r in range(1, rounds + 1)] for s in "ab"}
for r in range(rounds):
    print(f"round {r + 1}: A {medians['a'][r]:.2f} ms  B {medians['b'][r]:.2f} ms")
for s, name in zip("ab", names):
    m = medians[s]
    print(f"{s.upper()} {name}: median {statistics.median(m):.2f} ms, min {min(m):.2f} ms")
print(f"B / A (medians): {statistics.median(medians['b']) / statistics.median(medians['a']):.4f}")
PY
