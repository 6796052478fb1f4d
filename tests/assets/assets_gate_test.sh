#!/usr/bin/env bash
# The gate over the asset street with our shaders: every view passes, its stable error at least
# 10x under the threshold. Exit 0 also where no GL can be made (skipped, said so).
#   assets_gate_test.sh TRUELIGHT SUITE
set -euo pipefail
truelight=$1 suite=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
set +e
"$truelight" gate --suite "$suite" --out "$out" --no-diagnosis
code=$?
set -e
if [ "$code" = 3 ]; then
  echo "SKIP: no EGL/OpenGL here (exit 3)"
  exit 0
fi
python3 - "$out/report.json" "$code" <<'PY'
import json, sys
report, code = json.load(open(sys.argv[1])), int(sys.argv[2])
limit = report["thresholds"]["stableMaxError"] / 10
worst = max(v["stable"]["max"] for v in report["views"])
for v in report["views"]:
    print(f'{v["name"]}: stable max {v["stable"]["max"]:.3e}')
assert code == 0, f"the gate failed our shaders on the asset street (exit {code})"
assert worst <= limit, f"stable margin below 10x: {worst:.3e} > {limit:.3e}"
print(f"worst stable error {worst:.3e}: margin {report['thresholds']['stableMaxError'] / max(worst, 1e-30):.0f}x")
PY
