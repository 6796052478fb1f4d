# rt_reference: the Embree ray caster that computes the ground truth on its own path.
add_library(rt_reference STATIC
  src/camera_model.cpp
  src/embree_device.cpp
  src/hypothesis.cpp
  src/light_rig.cpp
  src/packet_tracer.cpp
  src/primary_visibility.cpp
  src/ray_scene.cpp
  src/reference_renderer.cpp
  src/spot_cull.cpp
  src/texture_sampler.cpp
  src/tile_cover.cpp)
target_include_directories(rt_reference PUBLIC include)
# -O3 here only (the project is -O2, see the top CMakeLists.txt): measured on the shaded frame,
# 1 thread, interleaved, 371 -> 314 ms, output identical bit for bit on the 25 check views (no
# -ffast-math: vectorizing does not reorder floating-point sums), and GCC 12 warns on none of
# this module's code at -O3.
target_compile_options(rt_reference PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
# The build machine's vector instructions where it has x86-64-v3's (AVX2, FMA, BMI2, F16C: every
# x86-64 CPU since 2013 or so): the project is built where it runs (README), and the frame takes
# 9% fewer instructions (docs/PERFORMANCE.md, session 8). -ffp-contract=off keeps every
# multiply and add rounded on its own, as the baseline ISA (which has no FMA) computes them: the
# output is the same bit for bit with either (scripts/check-isa-identity.sh, run by test.sh;
# with contraction allowed it differs on every view it renders). A binary built so stops with
# SIGILL on an older CPU: TRUELIGHT_RT_ISA=baseline builds one that runs anywhere.
set(TRUELIGHT_RT_ISA "auto" CACHE STRING
    "rt_reference's instruction set: auto (x86-64-v3 where the build machine has it), x86-64-v3 or baseline")
set_property(CACHE TRUELIGHT_RT_ISA PROPERTY STRINGS auto x86-64-v3 baseline)
if(TRUELIGHT_RT_ISA STREQUAL "auto")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs([[
    int main() {
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("f16c") ? 0 : 1;
    }]] TRUELIGHT_HOST_HAS_X86_64_V3)
  set(truelight_rt_v3 ${TRUELIGHT_HOST_HAS_X86_64_V3})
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
target_link_libraries(rt_reference PUBLIC scenes reports shared_shading embree TBB::tbb glm::glm
                                   PRIVATE truelight_warnings)

truelight_add_test(rt_reference_test LABEL cpu
  SOURCES tests/camera_model_test.cpp tests/primary_visibility_test.cpp
          tests/hypothesis_test.cpp tests/reference_renderer_test.cpp tests/spot_cull_test.cpp
          tests/texture_sampler_test.cpp
          tests/tile_cover_test.cpp tests/uniform_neighbourhoods_test.cpp
  LIBS rt_reference)
