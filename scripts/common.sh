# Shared by scripts/main.sh and scripts/test.sh: installs the dependencies, then configures and
# builds one build tree. Source it; it defines truelight_build.
set -euo pipefail
TRUELIGHT_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# truelight_cached_compiler LANG DIR: the C or CXX compiler DIR was configured with (empty if
# DIR is not configured).
truelight_cached_compiler() {
  sed -n "s/^CMAKE_$1_COMPILER:[A-Z]*=//p" "$2/CMakeCache.txt" 2>/dev/null || true
}

# truelight_build DIR [CMAKE_ARGS...]: configure and build into DIR: every target, or only
# those named in TRUELIGHT_TARGETS. A new DIR is configured with Clang unless CC and CXX name
# other compilers (the reference's frame is 14% faster built by Clang 14 than by GCC 12, with
# the same output: docs/PERFORMANCE.md); a configured DIR keeps its compilers (CMake would
# otherwise wipe its cache, and choices such as TRUELIGHT_RT_ISA with it), and CXX naming
# another one is an error.
truelight_build() {
  local dir=$1
  shift
  local compilers=()
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    compilers=(-DCMAKE_C_COMPILER="${CC:-clang}" -DCMAKE_CXX_COMPILER="${CXX:-clang++}")
  elif [ -n "${CXX:-}" ]; then
    local cached wanted
    cached=$(truelight_cached_compiler CXX "$dir")
    wanted=$(command -v "$CXX" || echo "$CXX")
    if [ "$(readlink -f "$cached")" != "$(readlink -f "$wanted")" ]; then
      echo "$dir was configured with $cached, not CXX=$CXX: remove $dir, or unset CXX" >&2
      return 2
    fi
  fi
  cmake -S "$TRUELIGHT_ROOT" -B "$dir" -G Ninja "${compilers[@]}" "$@" \
    >"$dir.configure.log" 2>&1 || {
    cat "$dir.configure.log"
    return 1
  }
  echo "$dir: $(truelight_cached_compiler CXX "$dir")"
  local targets=()
  for t in ${TRUELIGHT_TARGETS:-}; do targets+=(--target "$t"); done
  cmake --build "$dir" --parallel "$(nproc)" "${targets[@]}"
}

bash "$TRUELIGHT_ROOT/scripts/install-deps.sh"
