#!/usr/bin/env bash
# One process checks the same view 200 times (`check --soak 200`): after the warm-up, glibc's heap
# in use grows by less than 1 KiB an iteration and the resident memory by less than 64 KiB (the
# figures, and what the remaining growth is, are in docs/PERFORMANCE.md, "Soak"). A leaked plane
# of this 64x36 view is 9 KiB, a leaked view's layers several hundred. Not a timed test: it
# asserts memory only. In a sanitizer build the 200 checks run (a use after free or an overflow
# across repeated views shows there) but the figures are not judged: AddressSanitizer holds freed
# memory in its quarantine (256 MB by default), so the resident memory grows by what each
# iteration frees, and mallinfo does not see its heap.
# Usage: soak_test.sh TRUELIGHT SOURCE_DIR plain|sanitized. Exits 77 (skipped) without EGL.
set -u
truelight=$1
source=$2
build=${3:-plain}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$truelight" check "$source/scenes/focused/spot_falloff.json" --camera above --size 64x36 \
  --out "$work/report" --soak "${SOAK_ITERATIONS:-200}" >"$work/soak.txt" 2>"$work/err.txt"
rc=$?
if [ $rc -eq 3 ]; then
  echo "skipped: no EGL context here: $(tail -1 "$work/err.txt")"
  exit 77
fi
[ $rc -eq 0 ] || { echo "check --soak exited $rc"; cat "$work/err.txt"; exit 1; }
tail -1 "$work/soak.txt"
if [ "$build" = sanitized ]; then
  echo "sanitizer build: 200 checks ran clean; memory figures not judged (the quarantine)"
  exit 0
fi
python3 - "$work/soak.txt" <<'PY'
import re, sys
last = open(sys.argv[1]).read().splitlines()[-1]
m = re.search(r"resident (\S+) bytes/iteration, heap (\S+) bytes/iteration", last)
resident, heap = float(m.group(1)), float(m.group(2))
ok = heap < 1024 and resident < 65536
print(("ok" if ok else "FAIL") + f": heap {heap:.0f} B/iteration (< 1024), resident {resident:.0f} B/iteration (< 65536)")
sys.exit(0 if ok else 1)
PY
