#!/usr/bin/env bash
# Builds truelight and runs every test:
#   1. a release build, all tests (labels cpu and gl; gl tests use a headless EGL context; the
#      gl tests include the gate on every mutant), then the gate on the project's suite;
#   2. the release build installed into a temporary prefix and packaged as a .deb, and the gate
#      run from each with the source and build trees hidden (scripts/check-install.sh);
#   3. the same build on Mesa's second driver, softpipe (OpenGL 3.3 core, the course's version):
#      every gl test but the mutant gates, the shader mutants' grading matrix, the asset street's
#      gate (a known false alarm there) and all but two student sets, then the gate on the
#      project's suite at its size with every margin >= 10x, then four of the mutant gates
#      (docs/PERFORMANCE.md, "softpipe", has each one's time and why this subset);
#   4. where the release build's reference is x86-64-v3, the `truelight` command built again for
#      the baseline instruction set, and the reference's output of both compared byte for byte;
#   5. a Debug build with AddressSanitizer and UndefinedBehaviorSanitizer, all tests (two of the
#      student sets; not the grading classes nor the asset street's gate), by GCC (the release
#      build is Clang's: each compiler builds the project warning-free);
#   6. short libFuzzer runs (clang) of every fuzz target over its seed corpus.
# Set TRUELIGHT_QUICK=1 to run only the first.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$TRUELIGHT_ROOT"
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}

echo "== release build and tests"
truelight_build build -DCMAKE_BUILD_TYPE=Release -DTRUELIGHT_WERROR=ON
# As many tests at once as there are cores: most are single-threaded.
ctest --test-dir build --output-on-failure --timeout 600 -j "$(nproc)"

echo "== the gate on the project's suite (our shaders must pass every view)"
./build/apps/truelight gate --out build/gate-report

if [ "${TRUELIGHT_QUICK:-0}" = 1 ]; then
  exit 0
fi

echo "== the installed and the packaged truelight, away from the source and build trees"
bash scripts/check-install.sh build

echo "== softpipe (GALLIUM_DRIVER=softpipe, OpenGL 3.3 core): the gl tests, the gate, 4 mutants"
# The mutant gates (18 gate runs) are left to llvmpipe but for four: the correct set and a valid
# alternative (Blinn) must pass here too, a shader mutant (gouraud) and a raster fault (stencil
# outlines) must still be caught. The gate scripts run outside ctest, whose 300 s limit per
# gate test softpipe can pass on a loaded machine (measured: docs/PERFORMANCE.md). A gl test
# skips where no context can be made: first make sure the context is softpipe's.
GALLIUM_DRIVER=softpipe build/tests/shading_parity_test --gtest_filter='*Grid' | tee build/softpipe-parity.log
grep -q '^GL: softpipe, 3\.3 (Core Profile)' build/softpipe-parity.log || {
  echo "softpipe stage: the GL context is not softpipe's OpenGL 3.3 core (see above)"
  exit 1
}
# The student sets (27 gates) likewise: one accepted reading and one deviation run here.
# grading.matrix.shaders grades the 13 shader mutants through 22 probes (312 s on llvmpipe in
# CI, about three times that here): left to llvmpipe; the six raster-fault matrices run.
# assets.gate is a known false alarm on softpipe (2 of the asset street's 8 views over the
# stable threshold, 2.1e-3 and 6.3e-3, our own shaders): the tolerances are llvmpipe's until the
# per-driver calibration of issue 24 exists; it runs on llvmpipe only.
GALLIUM_DRIVER=softpipe ctest --test-dir build --output-on-failure --timeout 900 -L gl \
  -E '^(reports[.]gate[.]|student_sets[.]|grading[.]matrix[.]shaders$|assets[.]gate$)'
GALLIUM_DRIVER=softpipe ctest --test-dir build --output-on-failure --timeout 900 \
  -R '^student_sets[.](course-example-blinn|blinn[+]no-attenuation)$'
for mutant in correct valid-blinn gouraud fault-no-outline-stencil; do
  GALLIUM_DRIVER=softpipe bash reports/tests/mutant_gate_test.sh build/apps/truelight \
    "$TRUELIGHT_ROOT" "$mutant"
done

echo "== the reference's output on the baseline instruction set"
bash scripts/check-isa-identity.sh build build-baseline

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
CC=gcc CXX=g++ truelight_build build-asan -DCMAKE_BUILD_TYPE=Debug -DTRUELIGHT_SANITIZE=ON \
  -DTRUELIGHT_WERROR=ON
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# cpu tests with LeakSanitizer on; gl tests without it: Mesa's llvmpipe leaks 2x56 bytes per
# context from code without symbols (softpipe leaks nothing), which no suppression can name.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  LSAN_OPTIONS=suppressions=$TRUELIGHT_ROOT/scripts/lsan.supp:print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure --timeout 900 -L cpu -j "$(nproc)"
# The student sets' 27 gates run the code paths of the mutant gates: two of them here.
# Whole classes and scenes through every probe or view are orchestration over code the cpu
# tests and fuzzers run here: the grading matrices and grading.cli (8 and 3 classes through 22
# probes) and the asset street's gate (2048-pixel textures); in a Debug sanitizer build they
# would take most of an hour.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --timeout 900 -L gl \
  -E '^(student_sets[.].*|grading[.](matrix[.].*|cli)|assets[.]gate)$'
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --timeout 900 \
  -R '^student_sets[.](cel-diffuse-only|two-sided[+]no-normal-matrix)$'

echo "== libFuzzer runs (every target of cmake/TruelightFuzzing.cmake, 20 s each)"
TRUELIGHT_TARGETS=truelight_fuzzers truelight_build build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTRUELIGHT_FUZZ=ON -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
ctest --test-dir build-fuzz --output-on-failure -L fuzz --timeout 300
