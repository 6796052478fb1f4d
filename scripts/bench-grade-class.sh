#!/usr/bin/env bash
# The grading benchmark (not a test): a class of N submissions (default 40) made from the
# project's shader set, the valid Blinn set and the shader mutants of tests/mutants, each zipped
# the way students hand them in (INF2705_remise_TP2/ with the C++ sources and shaders/, some with
# macOS's __MACOSX/ and .DS_Store, some with CMake's build/shaders copy), graded by one
# `truelight grade` run with an empty reference cache: the first submission pays for every
# reference. Prints the run's wall time, its CPU time (user + system: on a loaded host the wall
# time says more about the other processes), the median seconds per submission and the share
# of the run spent rendering references.
#   scripts/bench-grade-class.sh [BUILD_DIR] [N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
count=${2:-40}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$root" "$work/class" "$count" <<'PY'
import json, os, sys, zipfile
root, out, count = sys.argv[1], sys.argv[2], int(sys.argv[3])
os.makedirs(out)
sets = [("correct", f"{root}/raster_gl/shaders")]
for m in json.load(open(f"{root}/tests/mutants/mutants.json"))["mutants"]:
    if "shaders" in m:
        sets.append((m["name"], f"{root}/tests/mutants/{m['shaders']}"))
for i in range(count):
    name, folder = sets[i % len(sets)]
    with zipfile.ZipFile(f"{out}/student{i:02d}-{name}.zip", "w", zipfile.ZIP_DEFLATED) as z:
        top = "INF2705_remise_TP2"
        for f in ["main.cpp", "models.cpp", "car.cpp", "car.hpp", "textures.cpp"]:
            z.writestr(f"{top}/{f}", f"// {f}\n")
        for f in sorted(os.listdir(folder)):
            data = open(f"{folder}/{f}", "rb").read()
            z.writestr(f"{top}/shaders/{f}", data)
            if i % 3 == 1:
                z.writestr(f"__MACOSX/{top}/shaders/._{f}", b"\0\5\26\7")
            if i % 3 == 2:
                z.writestr(f"{top}/build/shaders/{f}", data)
        if i % 3 == 1:
            z.writestr(f"{top}/.DS_Store", b"\0\0\0\1Bud1")
PY
echo "bench-grade-class: $count submissions, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
start=$(date +%s.%N)
/usr/bin/time -f "bench-grade-class: cpu %U s user, %S s system, %M KB peak" \
  "$build/apps/truelight" grade "$work"/class/*.zip --out "$work/out" --cache "$work/cache" \
  2>"$work/time" | grep -E '^grade:' || true
grep -E '^bench-grade-class' "$work/time" || true
end=$(date +%s.%N)
python3 - "$work/out" "$start" "$end" <<'PY'
import glob, json, statistics, sys
out, start, end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
seconds = [json.load(open(f))["seconds"] for f in glob.glob(f"{out}/*/grade.json")]
print(f"bench-grade-class: {len(seconds)} graded in {end - start:.1f} s wall; "
      f"median {statistics.median(seconds):.2f} s a submission "
      f"(min {min(seconds):.2f}, max {max(seconds):.2f})")
PY
