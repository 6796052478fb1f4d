#!/usr/bin/env bash
# The main job: installs what truelight needs, builds it, and shows what the street scene holds
# (by day and by night). Later this renders both ways, compares and writes the report.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$TRUELIGHT_ROOT"
truelight_build build -DCMAKE_BUILD_TYPE=Release
./build/apps/truelight scene info scenes/street/street.json
./build/apps/truelight scene info scenes/street/street.json --variant night
