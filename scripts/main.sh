#!/usr/bin/env bash
# The main job: installs what truelight needs, builds it, renders the street scene with the
# rasterizer and with the reference (by day and by night), compares them and writes the report.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$TRUELIGHT_ROOT"
export LP_NUM_THREADS=${LP_NUM_THREADS:-$(nproc)}
truelight_build build -DCMAKE_BUILD_TYPE=Release
./build/apps/truelight scene info scenes/street/street.json --variant night
status=0
for variant in default night; do
  ./build/apps/truelight check scenes/street/street.json --variant "$variant" \
    --out "report/street-$variant" || status=$?
  echo "report: $TRUELIGHT_ROOT/report/street-$variant/index.html"
done
exit $status
