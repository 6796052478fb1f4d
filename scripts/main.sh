#!/usr/bin/env bash
# The main job: installs what truelight needs, builds it, runs the project's default sweep (speed
# against accuracy, stability: report/sweep, 1.5 to 3 minutes here), renders the street scene
# with the rasterizer and with the reference (by day and by night), compares them and writes the
# reports, each with the sweep's charts. TRUELIGHT_SWEEP=0 skips the sweep (the reports then have
# no charts).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$TRUELIGHT_ROOT"
export LP_NUM_THREADS=${LP_NUM_THREADS:-$(nproc)}
truelight_build build -DCMAKE_BUILD_TYPE=Release
./build/apps/truelight scene info scenes/street/street.json --variant night
status=0
sweep=()
if [ "${TRUELIGHT_SWEEP:-1}" != 0 ]; then
  if ./build/apps/truelight sweep sweeps/configs/default.json --out report/sweep; then
    sweep=(--sweep report/sweep)
    echo "sweep: $TRUELIGHT_ROOT/report/sweep/index.html"
  else
    status=$?
    echo "main.sh: truelight sweep failed (exit $status); the reports will have no charts" >&2
  fi
fi
for variant in default night; do
  ./build/apps/truelight check scenes/street/street.json --variant "$variant" "${sweep[@]}" \
    --out "report/street-$variant" || status=$?
  echo "report: $TRUELIGHT_ROOT/report/street-$variant/index.html"
done
exit $status
