#!/usr/bin/env bash
# Builds truelight and runs every test:
#   1. a release build, all tests (labels cpu and gl; gl tests use a headless EGL context; the
#      gl tests include the gate on every mutant), then the gate on the project's suite;
#   2. the release build installed into a temporary prefix and packaged as a .deb, and the gate
#      run from each with the source and build trees hidden (scripts/check-install.sh);
#   3. the same build on Mesa's second driver, softpipe (OpenGL 3.3 core, the course's version):
#      every gl test but the mutant gates, the shader mutants' grading matrix, the asset street's
#      gate (a known false alarm there) and all but two student sets, then, at once, the gate on
#      the project's suite at its size with every margin >= 10x and three of the mutant gates
#      (docs/PERFORMANCE.md, "softpipe", has each one's time and why this subset);
#   4. where the release build's reference is x86-64-v3, the `truelight` command built again for
#      the baseline instruction set, and the reference's output of both compared byte for byte;
#   5. a Debug build with AddressSanitizer and UndefinedBehaviorSanitizer, all tests (four of the
#      mutant gates and two of the student sets; not the grading classes nor the asset street's
#      gate), by GCC (the release build is Clang's: each compiler builds the project,
#      benchmarks aside, warning-free);
#   6. short libFuzzer runs (clang) of every fuzz target over its seed corpus.
# Tests run as many at once as there are cores. Each stage's time is printed at the end.
# Set TRUELIGHT_QUICK=1 to run only the first.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$TRUELIGHT_ROOT"
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}

# truelight_stage TITLE: ends the running stage (its time recorded) and starts TITLE. The times
# are printed on exit, pass or fail, to keep CI within its budget (docs/PERFORMANCE.md, "CI").
truelight_stage_times=()
truelight_stage() {
  if [ -n "${truelight_stage_name:-}" ]; then
    truelight_stage_times+=("$(printf '%5d s  %s' $((SECONDS - truelight_stage_start)) \
      "$truelight_stage_name")")
  fi
  truelight_stage_name=$1 truelight_stage_start=$SECONDS
  [ -z "$1" ] || echo "== $1"
}
truelight_stage_report() {
  local code=$?
  truelight_stage ""
  echo "== stage times (exit $code, $SECONDS s in all)"
  printf '%s\n' "${truelight_stage_times[@]}"
}
trap truelight_stage_report EXIT

truelight_stage "release build"
truelight_build build -DCMAKE_BUILD_TYPE=Release -DTRUELIGHT_WERROR=ON
truelight_stage "release tests"
# As many tests at once as there are cores: most are single-threaded.
ctest --test-dir build --output-on-failure --timeout 600 -j "$(nproc)"

truelight_stage "the gate on the project's suite (our shaders must pass every view)"
./build/apps/truelight gate --out build/gate-report

if [ "${TRUELIGHT_QUICK:-0}" = 1 ]; then
  exit 0
fi

truelight_stage "the installed and the packaged truelight, away from the source and build trees"
bash scripts/check-install.sh build

truelight_stage "softpipe (GALLIUM_DRIVER=softpipe, OpenGL 3.3 core): the gl tests, the gate, 4 mutants"
# The mutant gates (18 gate runs) are left to llvmpipe but for four: the correct set and a valid
# alternative (Blinn) must pass here too, a shader mutant (gouraud) and a raster fault (stencil
# outlines) must still be caught. The gate scripts run outside ctest, whose 300 s limit per
# gate test softpipe can pass on a loaded machine (measured: docs/PERFORMANCE.md). A gl test
# skips where no context can be made: first make sure the context is softpipe's. softpipe
# renders on one thread: its tests and gates run as many at once as there are cores.
GALLIUM_DRIVER=softpipe build/tests/shading_parity_test --gtest_filter='*Grid' | tee build/softpipe-parity.log
grep -q '^GL: softpipe, 3\.3 (Core Profile)' build/softpipe-parity.log || {
  echo "softpipe stage: the GL context is not softpipe's OpenGL 3.3 core (see above)"
  exit 1
}
# The student sets (27 gates) likewise: one accepted reading and one deviation run here.
# grading.matrix.shaders grades the 13 shader mutants through 22 probes (312 s on llvmpipe in
# CI, about three times that here): left to llvmpipe; the six raster-fault matrices run.
# assets.gate fails on softpipe through a softpipe error (2 of the asset street's 8 views, on the
# grass: its lookups at the 32-texel seams of its texture cache's tiles read wrong texels; the
# reference and llvmpipe agree: docs/PERFORMANCE.md, "softpipe"): it runs on llvmpipe only.
GALLIUM_DRIVER=softpipe ctest --test-dir build --output-on-failure --timeout 900 -L gl \
  -E '^(reports[.]gate[.]|student_sets[.]|grading[.]matrix[.]shaders$|assets[.]gate$)' \
  -j "$(nproc)"
GALLIUM_DRIVER=softpipe ctest --test-dir build --output-on-failure --timeout 900 \
  -R '^student_sets[.](course-example-blinn|blinn[+]no-attenuation)$' -j "$(nproc)"
softpipe_gates=(correct valid-blinn gouraud fault-no-outline-stencil)
declare -A softpipe_pids
for mutant in "${softpipe_gates[@]}"; do
  GALLIUM_DRIVER=softpipe bash reports/tests/mutant_gate_test.sh build/apps/truelight \
    "$TRUELIGHT_ROOT" "$mutant" >"build/softpipe-gate-$mutant.log" 2>&1 &
  softpipe_pids[$mutant]=$!
done
softpipe_failed=0
for mutant in "${softpipe_gates[@]}"; do
  code=0
  wait "${softpipe_pids[$mutant]}" || code=$?
  echo "-- softpipe, the gate on $mutant: exit $code"
  cat "build/softpipe-gate-$mutant.log"
  [ "$code" = 0 ] || softpipe_failed=1
done
[ "$softpipe_failed" = 0 ] || { echo "softpipe stage: a mutant gate failed (see above)"; exit 1; }

truelight_stage "the reference's output on the baseline instruction set"
bash scripts/check-isa-identity.sh build build-baseline

truelight_stage "AddressSanitizer + UndefinedBehaviorSanitizer build"
# No benchmarks: they time the release build (the release stage builds them, warning-free).
CC=gcc CXX=g++ truelight_build build-asan -DCMAKE_BUILD_TYPE=Debug -DTRUELIGHT_SANITIZE=ON \
  -DTRUELIGHT_WERROR=ON -DTRUELIGHT_BUILD_BENCHMARKS=OFF
truelight_stage "AddressSanitizer + UndefinedBehaviorSanitizer tests"
# ctest -j starts the longest tests first by their times of an earlier run: a first run here
# takes the release build's, which rank the tests about as the sanitizer build's do.
if [ ! -f build-asan/Testing/Temporary/CTestCostData.txt ] &&
  [ -f build/Testing/Temporary/CTestCostData.txt ]; then
  mkdir -p build-asan/Testing/Temporary
  cp build/Testing/Temporary/CTestCostData.txt build-asan/Testing/Temporary/
fi
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# cpu tests with LeakSanitizer on; gl tests without it: Mesa's llvmpipe leaks 2x56 bytes per
# context from code without symbols (softpipe leaks nothing), which no suppression can name.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  LSAN_OPTIONS=suppressions=$TRUELIGHT_ROOT/scripts/lsan.supp:print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure --timeout 900 -L cpu -j "$(nproc)"
# Gates over whole suites, classes and scenes are orchestration over code the unit tests (every
# raster fault, every hypothesis) and the fuzzers run here: the 18 mutant gates (300 s and more
# each in this build at load 10), the 27 student sets' gates, the grading matrices and
# grading.cli (8 and 3 classes through 22 probes) and the asset street's gate (2048-pixel
# textures) would take well over an hour. Four mutant gates run here (the project's set and the
# valid Blinn set must pass, a shader mutant and a raster fault other than softpipe's must be
# diagnosed) and two student sets (an accepted reading and a deviation).
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --timeout 900 -L gl \
  -E '^(reports[.]gate[.].*|student_sets[.].*|grading[.](matrix[.].*|cli)|assets[.]gate)$' \
  -j "$(nproc)"
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --timeout 900 -j "$(nproc)" -R \
  '^(reports[.]gate[.](correct|valid-blinn|observer-world|fault-stale-texture)|student_sets[.](cel-diffuse-only|two-sided[+]no-normal-matrix))$'

truelight_stage "libFuzzer build (every target of cmake/TruelightFuzzing.cmake)"
TRUELIGHT_TARGETS=truelight_fuzzers truelight_build build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTRUELIGHT_FUZZ=ON -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
truelight_stage "libFuzzer runs"
# One fuzzer a core: libFuzzer runs on one thread, for a fixed time (-max_total_time).
ctest --test-dir build-fuzz --output-on-failure -L fuzz --timeout 300 -j "$(nproc)"
