# Shared by scripts/main.sh and scripts/test.sh: installs the dependencies, then configures and
# builds one build tree. Source it; it defines truelight_build.
set -euo pipefail
TRUELIGHT_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# truelight_build DIR [CMAKE_ARGS...]: configure and build into DIR: every target, or only
# those named in TRUELIGHT_TARGETS.
truelight_build() {
  local dir=$1
  shift
  cmake -S "$TRUELIGHT_ROOT" -B "$dir" -G Ninja "$@" >"$dir.configure.log" 2>&1 || {
    cat "$dir.configure.log"
    return 1
  }
  local targets=()
  for t in ${TRUELIGHT_TARGETS:-}; do targets+=(--target "$t"); done
  cmake --build "$dir" --parallel "$(nproc)" "${targets[@]}"
}

bash "$TRUELIGHT_ROOT/scripts/install-deps.sh"
