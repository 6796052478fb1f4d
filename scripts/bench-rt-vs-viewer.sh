#!/usr/bin/env bash
# Runs the reference's primary visibility benchmark side by side with Embree's own `viewer`
# (package embree-tools) on the same geometry (truelight scene export-obj), camera and size,
# and the full shaded frame (bench/rt_reference_bench), in ROUNDS rounds, and prints the ratios.
# Usage: [ROUNDS=N] [TRUELIGHT_THREADS=T] scripts/bench-rt-vs-viewer.sh [BUILD_DIR] [CAMERA]
#   (defaults: 3 rounds, 2 threads, build, overview)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
camera=${2:-overview}
threads=${TRUELIGHT_THREADS:-2}
rounds=${ROUNDS:-3}
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS must be a whole number >= 1, not '$rounds'" >&2; exit 2; }
scene=$root/scenes/street/street.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$build/apps/truelight" scene export-obj "$scene" --variant night --out "$tmp/street.obj"
# The course's camera looks along rotateY(yaw) * rotateX(pitch) * (0, 0, -1).
read -r vp vi < <(python3 - "$scene" "$camera" <<'PY'
import json, math, sys
c = json.load(open(sys.argv[1]))["cameras"][sys.argv[2]]
yaw, pitch = math.radians(c["yaw"]), math.radians(c["pitch"])
p = c["position"]
f = (-math.sin(yaw) * math.cos(pitch), math.sin(pitch), -math.cos(yaw) * math.cos(pitch))
print(",".join(map(str, p)), ",".join(str(p[i] + f[i]) for i in range(3)))
PY
)
fov=$(python3 -c "import json,sys; print(json.load(open('$scene'))['cameras']['$camera']['fovY'])")
# Runs a command with its output in LOG; shows the lines matching PATTERN, or the whole log and
# stops where the command fails or prints none of them.
run() {
  local log=$1 pattern=$2
  shift 2
  if ! "$@" >"$log" 2>&1 || ! grep -E "$pattern" "$log"; then
    echo "failed or printed no figures: $*" >&2
    cat "$log" >&2
    exit 1
  fi
}
# ROUNDS rounds (default 3), each the viewer, then ours, in turn: the host's speed drifts, so the
# ratios are taken within a round and their median is the figure.
for ((r = 1; r <= rounds; r++)); do
  echo "== round $r of $rounds: Embree viewer, $threads threads"
  run "$tmp/viewer$r.txt" "MRAYPS_(AVG|MAX)|RENDER_AVG " \
    viewer -i "$tmp/street.obj" --vp ${vp//,/ } --vi ${vi//,/ } --vu 0 1 0 --fov "$fov" \
    --size 1280 720 --threads "$threads" --benchmark 3 10
  echo "== round $r: truelight primary visibility, $threads threads"
  run "$tmp/visibility$r.log" "median" env TRUELIGHT_THREADS="$threads" \
    "$build/bench/rt_visibility_bench" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_out="$tmp/visibility$r.json"
  echo "== round $r: truelight shaded reference frame, $threads threads"
  run "$tmp/reference$r.log" "median" env TRUELIGHT_THREADS="$threads" \
    "$build/bench/rt_reference_bench" --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true --benchmark_out="$tmp/reference$r.json"
done
echo "== ratios (each round's own, then their median)"
python3 - "$tmp" "$rounds" <<'PY'
import json, re, statistics, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
def medians(path):
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"]] = b
    return out
ratios = {}
for r in range(1, rounds + 1):
    text = open(f"{tmp}/viewer{r}.txt").read()
    fps = float(re.search(r"BENCHMARK_RENDER_AVG\s+([0-9.]+)", text).group(1))
    mrays = float(re.search(r"BENCHMARK_RENDER_MRAYPS_AVG\s+([0-9.]+)", text).group(1))
    viewer_ms = 1000.0 / fps
    print(f"round {r}: viewer {mrays:.1f} Mrays/s, {viewer_ms:.1f} ms a frame")
    for name, b in medians(f"{tmp}/visibility{r}.json").items():
        if "Mrays/s" in b:
            x = b["Mrays/s"] / mrays
            ratios.setdefault((name, "Mrays/s", ">= 0.9"), []).append(x)
            print(f"  {name}: {b['Mrays/s']:.1f} Mrays/s = {x:.2f}x the viewer's")
    for name, b in medians(f"{tmp}/reference{r}.json").items():
        if "ReferenceFrame" in name:
            ms = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
            x = ms / viewer_ms
            ratios.setdefault((name, "frame time", "<= 3"), []).append(x)
            print(f"  {name}: {ms:.0f} ms = {x:.1f}x the viewer's frame")
print("median over the rounds:")
for (name, what, target), xs in ratios.items():
    print(f"  {name}: {statistics.median(xs):.2f}x the viewer's {what} (target {target}; "
          f"rounds {min(xs):.2f} to {max(xs):.2f})")
PY
