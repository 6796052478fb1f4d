#!/usr/bin/env bash
# Configures the project twice, in temporary folders, with the build's compilers:
#   1. the tool alone (BUILD_TESTING=OFF, TRUELIGHT_BUILD_BENCHMARKS=OFF) with GoogleTest and
#      Google Benchmark made unfindable: it must configure and generate, never look for either
#      (CMake reports the CMAKE_DISABLE_FIND_PACKAGE_* variables unused), link neither, and keep
#      the user's CMAKE_CXX_FLAGS_RELEASE (rt_reference's own flags added after it, unchanged);
#   2. with the tests on and GoogleTest unfindable: it must stop and say what to install or turn
#      off; its cache still shows the project's default Release flags (-O2 -DNDEBUG).
# Usage: configure_options_test.sh SOURCE_DIR C_COMPILER CXX_COMPILER
set -uo pipefail
src=$1 cc=$2 cxx=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
check() {  # check NAME COMMAND...
  local name=$1
  shift
  if "$@"; then echo "ok: $name"; else echo "FAIL: $name" >&2; failed=1; fi
}

cmake -S "$src" -B "$work/tool" -G Ninja -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DTRUELIGHT_BUILD_BENCHMARKS=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" >"$work/tool.log" 2>&1
check "the tool alone configures and generates" test $? -eq 0
unused=$(sed -n '/not used by the project/,/^--/p' "$work/tool.log")
check "GoogleTest is not looked for" grep -q CMAKE_DISABLE_FIND_PACKAGE_GTest <<<"$unused"
check "Google Benchmark is not looked for" grep -q CMAKE_DISABLE_FIND_PACKAGE_benchmark <<<"$unused"
check "nothing links either" test "$(grep -cE 'gtest|benchmark' "$work/tool/build.ninja")" -eq 0
check "the truelight target is there" grep -q 'build apps/truelight:' "$work/tool/build.ninja"
check "no test is registered" test ! -e "$work/tool/CTestTestfile.cmake"
check "the user's Release flags are kept" \
  grep -qx 'CMAKE_CXX_FLAGS_RELEASE:STRING=-O1 -DNDEBUG' "$work/tool/CMakeCache.txt"
check "rt_reference's flags follow them unchanged" \
  grep -qE -- '-O1 -DNDEBUG -O3 -ffp-contract=off( -march=x86-64-v3)? ' \
  "$work/tool/compile_commands.json"

cmake -S "$src" -B "$work/tests" -G Ninja -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON >"$work/tests.log" 2>&1
check "the tests without GoogleTest stop the configure" test $? -ne 0
check "... saying what to do" grep -q "install libgtest-dev.*or configure with -DBUILD_TESTING=OFF" \
  <(tr -d '\n' <"$work/tests.log" | tr -s ' ')
check "the project's default Release flags" \
  grep -qx 'CMAKE_CXX_FLAGS_RELEASE:STRING=-O2 -DNDEBUG' "$work/tests/CMakeCache.txt"
exit "$failed"
