#!/usr/bin/env bash
# Runs the reference's primary visibility benchmark side by side with Embree's own `viewer`
# (package embree-tools) on the same geometry (truelight scene export-obj), camera and size.
# Usage: scripts/bench-rt-vs-viewer.sh [BUILD_DIR] [CAMERA]   (defaults: build, overview)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
camera=${2:-overview}
threads=${TRUELIGHT_THREADS:-2}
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
echo "== Embree viewer, $threads threads"
viewer -i "$tmp/street.obj" --vp ${vp//,/ } --vi ${vi//,/ } --vu 0 1 0 --fov "$fov" \
  --size 1280 720 --threads "$threads" --benchmark 3 10 2>&1 | grep -E "MRAYPS_(AVG|MAX)|RENDER_AVG "
echo "== truelight primary visibility, $threads threads"
TRUELIGHT_THREADS=$threads "$build/bench/rt_visibility_bench" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true 2>&1 | grep -E "median|mean"
echo "== truelight shaded reference frame, $threads threads"
TRUELIGHT_THREADS=$threads "$build/bench/rt_reference_bench" --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true 2>&1 | grep -E "median"
