# rt_reference: the Embree ray caster that computes the ground truth on its own path.
add_library(rt_reference STATIC
  src/camera_model.cpp
  src/embree_device.cpp
  src/fragment_readings.cpp
  src/hypothesis.cpp
  src/light_rig.cpp
  src/packet_tracer.cpp
  src/primary_visibility.cpp
  src/ray_scene.cpp
  src/readings.cpp
  src/reference_renderer.cpp
  src/screen_plane.cpp
  src/spot_cull.cpp
  src/texture_sampler.cpp
  src/tile_cover.cpp
  src/uniform_neighbourhoods.cpp)
target_include_directories(rt_reference PUBLIC include)
# -O3 here only (the project is -O2, see the top CMakeLists.txt): measured on the shaded frame,
# 1 thread, interleaved, 371 -> 314 ms, output identical bit for bit on the 25 check views (no
# -ffast-math: vectorizing does not reorder floating-point sums), and GCC 12 warns on none of
# this module's code at -O3.
target_compile_options(rt_reference PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
# The build machine's vector instructions where it has all of x86-64-v3's (AVX, AVX2, FMA, F16C,
# BMI1, BMI2, LZCNT, MOVBE, and the OS saving the AVX registers: Intel's Haswell and AMD's
# Excavator and later, but not every Atom, Celeron or Pentium since): the project is built where
# it runs (README), and the frame takes 9% fewer instructions (docs/PERFORMANCE.md, session 8).
# -ffp-contract=off keeps every multiply and add rounded on its own, as the baseline ISA (which
# has no FMA) computes them: the output is the same bit for bit with either
# (scripts/check-isa-identity.sh, run by test.sh; with contraction allowed it differs on every
# view it renders). A binary built so stops with SIGILL on an older CPU:
# TRUELIGHT_RT_ISA=baseline builds one that runs on any x86-64. Cross-compiling, or on another
# architecture, auto means the baseline (the probe would test the build machine, or an emulator).
set(TRUELIGHT_RT_ISA "auto" CACHE STRING
    "rt_reference's instruction set: auto (x86-64-v3 where the build machine has it), x86-64-v3 or baseline")
set_property(CACHE TRUELIGHT_RT_ISA PROPERTY STRINGS auto x86-64-v3 baseline)
if(TRUELIGHT_RT_ISA STREQUAL "auto")
  if(CMAKE_CROSSCOMPILING OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(truelight_rt_v3 OFF)
  else()
    include(CheckCXXSourceRuns)
    # CPUID and XGETBV themselves (GCC's and Clang's <cpuid.h>): Clang 14's __builtin_cpu_supports
    # knows neither "x86-64-v3" nor "f16c".
    check_cxx_source_runs([[
      #include <cpuid.h>
      int main() {
        unsigned a, b, c, d;
        if (!__get_cpuid(1, &a, &b, &c, &d)) return 1;
        const unsigned leaf1 = c;  // FMA 12, MOVBE 22, OSXSAVE 27, AVX 28, F16C 29
        const unsigned need1 = (1u << 12) | (1u << 22) | (1u << 27) | (1u << 28) | (1u << 29);
        if ((leaf1 & need1) != need1) return 1;
        unsigned lo, hi;
        __asm__("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
        if ((lo & 6u) != 6u) return 1;  // the OS saves the XMM and YMM registers
        if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return 1;
        const unsigned need7 = (1u << 3) | (1u << 5) | (1u << 8);  // BMI1, AVX2, BMI2
        if ((b & need7) != need7) return 1;
        if (!__get_cpuid(0x80000001u, &a, &b, &c, &d)) return 1;
        return (c & (1u << 5)) != 0 ? 0 : 1;  // LZCNT
      }]] TRUELIGHT_HOST_HAS_X86_64_V3)
    set(truelight_rt_v3 ${TRUELIGHT_HOST_HAS_X86_64_V3})
  endif()
elseif(TRUELIGHT_RT_ISA STREQUAL "x86-64-v3")
  set(truelight_rt_v3 ON)
elseif(TRUELIGHT_RT_ISA STREQUAL "baseline")
  set(truelight_rt_v3 OFF)
else()
  message(FATAL_ERROR "TRUELIGHT_RT_ISA is auto, x86-64-v3 or baseline, not '${TRUELIGHT_RT_ISA}'")
endif()
target_compile_options(rt_reference PRIVATE -ffp-contract=off)
if(truelight_rt_v3)
  target_compile_options(rt_reference PRIVATE -march=x86-64-v3)
  set(TRUELIGHT_RT_ISA_USED "x86-64-v3" CACHE INTERNAL "rt_reference's instruction set")
else()
  set(TRUELIGHT_RT_ISA_USED "baseline" CACHE INTERNAL "rt_reference's instruction set")
endif()
message(STATUS "rt_reference's instruction set: ${TRUELIGHT_RT_ISA_USED}")
target_link_libraries(rt_reference PUBLIC scenes images shared_shading embree TBB::tbb glm::glm
                                   PRIVATE truelight_warnings)

truelight_add_test(rt_reference_test LABEL cpu
  SOURCES tests/camera_model_test.cpp tests/primary_visibility_test.cpp
          tests/hypothesis_test.cpp tests/reference_renderer_test.cpp tests/spot_cull_test.cpp
          tests/screen_plane_test.cpp tests/texture_sampler_test.cpp
          tests/packet_tracer_test.cpp tests/readings_test.cpp tests/tile_cover_test.cpp
          tests/uniform_neighbourhoods_test.cpp
  LIBS rt_reference)
