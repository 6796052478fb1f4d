#!/usr/bin/env bash
# The installed and the packaged truelight run on their own, away from the source and build
# trees: installs BUILD into a temporary prefix (cmake --install), builds the Debian package
# (cpack -G DEB) and unpacks it (dpkg-deb -x), then, for each, checks the files installed (the
# binary, its data, the man page, the bash completion), that the binary names no source or build
# path, and runs `truelight gate` on the project's suite with the source and build trees hidden
# (an empty read-only tmpfs mounted over each, in a private mount namespace) and every file
# system call traced (strace): a call that names a path under either tree fails the check, as
# does a gate that does not pass. Also: the package's Depends are Debian packages, a binary
# without its data and a wrong TRUELIGHT_DATA_DIR exit 3 with a message.
# Usage: scripts/check-install.sh [BUILD]   (default: build; configured and built)
set -euo pipefail
TRUELIGHT_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$TRUELIGHT_ROOT"
build=$(cd "${1:-build}" && pwd)
src=$TRUELIGHT_ROOT
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
check() {  # check NAME COMMAND...
  local name=$1
  shift
  if "$@"; then echo "ok: $name"; else echo "FAIL: $name" >&2; failed=1; fi
}

# The man page and the completion are built with the binary.
cmake --build "$build" >"$work/build.log" 2>&1 || {
  cat "$work/build.log"
  exit 1
}
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/package" >"$work/cpack.log" 2>&1 || {
  cat "$work/cpack.log"
  exit 1
}
deb=$(ls "$work"/package/truelight_*.deb)
dpkg-deb -x "$deb" "$work/deb"
echo "package: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB"

# Depends: what dpkg-shlibdeps found for the binary's libraries, and what it loads without
# linking (libGL, Mesa's drivers); apt resolves them all (a simulated install, nothing changed).
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
check "dpkg-shlibdeps filled Depends" grep -qE '(^|, )libc6 .*libembree3' <<<"$depends"
check "Depends names libGL and Mesa's drivers" grep -qE '^libgl1, libgl1-mesa-dri' <<<"$depends"
check "apt can install the package (simulated)" \
  bash -c "apt-get install --simulate --no-install-recommends '$deb' >'$work/apt.log' 2>&1"

# run_hidden LOG COMMAND...: runs COMMAND in $work with the source and build trees hidden and
# its file system calls traced into LOG.
run_hidden() {
  local log=$1
  shift
  local as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(--map-root-user)
  env -u TRUELIGHT_DATA_DIR unshare --mount --propagation private "${as_root[@]}" \
    bash -c 'set -e; build=$1 src=$2 work=$3; shift 3
      mount -t tmpfs -o ro,size=16k truelight-hidden "$build"
      mount -t tmpfs -o ro,size=16k truelight-hidden "$src"
      cd "$work"
      test -z "$(ls -A "$src")"
      exec "$@"' _ "$build" "$src" "$work" \
    strace -f -qq -e trace=%file -o "$log" "$@"
}

for root in "$work/prefix" "$work/deb/usr"; do
  where=${root#"$work"/}
  bin=$root/bin/truelight
  check "$where: bin/truelight" test -x "$bin"
  check "$where: the data marker" test -f "$root/share/truelight/truelight-data"
  check "$where: the man page lists the subcommands" \
    bash -c "zcat '$root/share/man/man1/truelight.1.gz' | grep -q 'truelight gate'"
  check "$where: the bash completion" \
    bash -c "source '$root/share/bash-completion/completions/truelight' && complete -p truelight >/dev/null"
  check "$where: the binary names no source or build path" \
    bash -c "! strings '$bin' | grep -qF -e '$src' -e '$build'"

  log=$work/${where//\//-}.strace
  start=$(date +%s%N)
  if run_hidden "$log" "$bin" gate --out "$work/gate-${where//\//-}" >"$work/gate.log" 2>&1; then
    check "$where: truelight gate passes with the trees hidden" true
  else
    tail -20 "$work/gate.log"
    check "$where: truelight gate passes with the trees hidden" false
  fi
  echo "$where: gate in $((($(date +%s%N) - start) / 1000000)) ms"
  check "$where: the gate read the installed data" \
    grep -qF "\"$root/share/truelight/raster_gl/shaders/phong.vs.glsl\"" "$log"
  check "$where: the gate wrote junit.xml" test -s "$work/gate-${where//\//-}/junit.xml"
  touched=$(grep -F -e "\"$src" -e "\"$build" "$log" || true)
  check "$where: no call named the source or build tree" test -z "$touched"
  [ -z "$touched" ] || head -5 <<<"$touched" >&2
done

# The binary without its data, and a wrong TRUELIGHT_DATA_DIR: exit 3, saying what to do.
mkdir -p "$work/alone/bin"
cp "$work/prefix/bin/truelight" "$work/alone/bin/"
set +e
env -u TRUELIGHT_DATA_DIR "$work/alone/bin/truelight" gate --out "$work/alone/out" 2>"$work/alone.err"
code=$?
TRUELIGHT_DATA_DIR=$work/alone "$work/prefix/bin/truelight" gate --out "$work/alone/out" \
  2>"$work/wrong.err"
wrong=$?
set -e
check "a binary without its data exits 3" test "$code" -eq 3
check "... and says where it looked" grep -qF "$work/alone/share/truelight" "$work/alone.err"
check "a wrong TRUELIGHT_DATA_DIR exits 3" test "$wrong" -eq 3
check "... and names it" grep -qF "TRUELIGHT_DATA_DIR=$work/alone" "$work/wrong.err"
check "nothing was written" test ! -e "$work/alone/out"
exit "$failed"
