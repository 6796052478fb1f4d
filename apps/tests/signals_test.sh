#!/usr/bin/env bash
# SIGINT and SIGTERM end a command cleanly (docs/SECURITY.md, "Interruptions"): real processes,
# real signals. `render` killed while it writes its EXR exits 130 / 143, leaves no temporary file
# and the earlier render of the same name intact; `sweep` killed while it measures leaves its
# --out folder exactly as it was and no staging folder; killed while charts.py draws, the same,
# and charts.py ends too; a first Ctrl-C while it measures stops it cleanly, and the folder then
# holds results.json and charts that agree. Usage: signals_test.sh TRUELIGHT SOURCE_DIR
set -u
truelight=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0 cases=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { cases=$((cases + 1)); }

# Waits (up to 300 s) until COMMAND succeeds or process PID ends; 0 if COMMAND succeeded.
wait_for() {
  local pid=$1
  shift
  for _ in $(seq 30000); do
    if eval "$@"; then return 0; fi
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.01
  done
  return 1
}

digest() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 -r sha256sum); }
leftovers() { find "$1" -mindepth 1 \( -name '.*' -o -name '*.tmp*' \) 2>/dev/null; }

# --- render, interrupted while its EXR is written -------------------------------------------
scene=$source/scenes/focused/spot_falloff.json
out=$work/render
"$truelight" render "$scene" --renderer rt --size 64x36 --out "$out" >/dev/null || exit 1
before=$(digest "$out")
for signal in INT TERM; do
  "$truelight" render "$scene" --renderer rt --size 2560x1440 --out "$out" >"$work/r.txt" 2>&1 &
  pid=$!
  # The temporary EXR appears beside the two earlier files once the render is done.
  if ! wait_for $pid '[ "$(ls -A "$out" | grep -c exr)" -gt 1 ]'; then
    wait $pid
    fail "render ($signal): no temporary EXR seen before it ended"
    continue
  fi
  kill -s $signal $pid
  wait $pid
  rc=$?
  want=$([ $signal = INT ] && echo 130 || echo 143)
  [ $rc -eq "$want" ] && ok || fail "render killed by SIG$signal exited $rc, expected $want"
  [ -z "$(leftovers "$out")" ] && ok || fail "render SIG$signal left: $(leftovers "$out")"
  [ "$(digest "$out")" = "$before" ] && ok || fail "render SIG$signal changed the earlier render"
done

# --- sweep --------------------------------------------------------------------------------
# A reference-only configuration (no GL needed): quick points, as many as wanted.
config() {  # config FILE VALUES
  python3 - "$1" "$2" "$scene" <<'PY'
import json, sys
values = [1 + 3 * i for i in range(int(sys.argv[2]))]
json.dump({"format": "truelight-sweep-config/1", "charts": [{
    "name": "shininess", "kind": "stability", "title": "t", "sentence": "s",
    "scene": sys.argv[3], "camera": "above", "size": [32, 18], "repeats": 1, "referenceSpp": 1,
    "parameter": {"name": "shininess", "values": values,
                  "patch": {"materials": {"matte": {"shininess": "$value"}}}},
    "methods": [{"name": "rt 1", "renderer": "rt"}, {"name": "rt 2", "renderer": "rt", "spp": 2}]}]},
    open(sys.argv[1], "w"))
PY
}
staged_points() {  # the points in the running sweep's staging folder only (0 if none yet)
  python3 -c "import glob,json,sys; f=glob.glob(sys.argv[1]+'/.sweep.staging-*/results.json'); print(len(json.load(open(f[0]))['points']) if f else 0)" "$work" 2>/dev/null || echo 0
}
config "$work/short.json" 3
config "$work/long.json" 2000
dir=$work/sweep
"$truelight" sweep "$work/short.json" --out "$dir" --quiet >/dev/null 2>"$work/s.txt" || {
  cat "$work/s.txt"; exit 1; }
before=$(digest "$dir")

"$truelight" sweep "$work/long.json" --out "$dir" --quiet >/dev/null 2>&1 &
pid=$!
wait_for $pid '[ "$(staged_points)" -ge 2 ]' || fail "sweep: no point measured"
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 143 ] && ok || fail "sweep killed by SIGTERM while measuring exited $rc, expected 143"
[ "$(digest "$dir")" = "$before" ] && ok || fail "sweep SIGTERM changed the earlier sweep"
[ -z "$(leftovers "$work")" ] && ok || fail "sweep SIGTERM left: $(leftovers "$work")"

# Killed while charts.py draws: the child ends too, nothing is left.
config "$work/charts.json" 40
"$truelight" sweep "$work/charts.json" --out "$dir" --quiet >/dev/null 2>&1 &
pid=$!
if wait_for $pid 'pgrep -P $pid -f charts.py >/dev/null'; then
  child=$(pgrep -P $pid -f charts.py)
  kill -TERM $pid
  wait $pid
  rc=$?
  [ $rc -eq 143 ] && ok || fail "sweep killed by SIGTERM while charting exited $rc, expected 143"
  sleep 0.2
  ! kill -0 "$child" 2>/dev/null && ok || fail "charts.py ($child) outlived the sweep"
  [ "$(digest "$dir")" = "$before" ] && ok || fail "sweep SIGTERM in charts changed the earlier sweep"
  [ -z "$(leftovers "$work")" ] && ok || fail "sweep SIGTERM in charts left: $(leftovers "$work")"
else
  wait $pid
  fail "sweep: charts.py never seen running"
fi

# A first Ctrl-C stops after the point being measured; the folder then agrees with itself. The
# earlier sweep's results.json does not count: the signal must come once this sweep measures.
"$truelight" sweep "$work/long.json" --out "$dir" --quiet >/dev/null 2>&1 &
pid=$!
wait_for $pid '[ "$(staged_points)" -ge 2 ]' || fail "sweep: no point measured"
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] && ok || fail "sweep stopped by SIGINT exited $rc, expected 130"
[ -z "$(leftovers "$work")" ] && ok || fail "sweep SIGINT left: $(leftovers "$work")"
python3 - "$dir" <<'PY' && ok || fail "sweep SIGINT: results.json and the charts disagree"
import json, os, sys
d = sys.argv[1]
r = json.load(open(os.path.join(d, "results.json")))
c = json.load(open(os.path.join(d, "charts.json")))
assert r["complete"] is False and 2 <= len(r["points"]) < 4000, (r["complete"], len(r["points"]))
assert c["points"] == len(r["points"]), (c["points"], len(r["points"]))
for chart in c["charts"]:
    for f in (chart["png"], chart["svg"]):
        assert os.path.getsize(os.path.join(d, f)) > 0, f
PY

echo "signals: $cases checks, $failures failed"
[ $failures -eq 0 ]
