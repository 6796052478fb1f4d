# The instruction set rt_reference is compiled for (TRUELIGHT_RT_ISA), and the probe of the build
# machine's CPU that `auto` rests on.
#
# auto means the build machine's vector instructions where it has all of x86-64-v3's (AVX, AVX2,
# FMA, F16C, BMI1, BMI2, LZCNT, MOVBE, and the OS saving the AVX registers: Intel's Haswell and
# AMD's Excavator and later, but not every Atom, Celeron or Pentium since): the project is built
# where it runs (README), and the frame takes 9% fewer instructions (docs/PERFORMANCE.md). The
# output is the same bit for bit with either, since rt_reference is built with -ffp-contract=off
# (its CMakeLists.txt; scripts/check-isa-identity.sh). A binary built so stops with SIGILL on an
# older CPU: TRUELIGHT_RT_ISA=baseline builds one that runs on any x86-64 (a package meant for
# other machines wants it). Cross-compiling, or on another architecture, auto means the baseline
# (the probe would test the build machine, or an emulator).
set(TRUELIGHT_RT_ISA "auto" CACHE STRING
    "rt_reference's instruction set: auto (x86-64-v3 where the build machine has it), x86-64-v3 or baseline")
set_property(CACHE TRUELIGHT_RT_ISA PROPERTY STRINGS auto x86-64-v3 baseline)

# truelight_host_has_x86_64_v3(OUT): whether the build machine runs x86-64-v3 code (CPUID and
# XGETBV themselves, through GCC's and Clang's <cpuid.h>: Clang 14's __builtin_cpu_supports knows
# neither "x86-64-v3" nor "f16c"). The result is cached as TRUELIGHT_HOST_HAS_X86_64_V3.
function(truelight_host_has_x86_64_v3 out)
  if(CMAKE_CROSSCOMPILING OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(${out} OFF PARENT_SCOPE)
    return()
  endif()
  include(CheckCXXSourceRuns)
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
  set(${out} ${TRUELIGHT_HOST_HAS_X86_64_V3} PARENT_SCOPE)
endfunction()

# truelight_target_isa(TARGET): compiles TARGET for TRUELIGHT_RT_ISA (adds -march=x86-64-v3 where
# it resolves to x86-64-v3) and records the choice as TRUELIGHT_RT_ISA_USED (read by
# scripts/check-isa-identity.sh).
function(truelight_target_isa target)
  if(TRUELIGHT_RT_ISA STREQUAL "auto")
    truelight_host_has_x86_64_v3(v3)
  elseif(TRUELIGHT_RT_ISA STREQUAL "x86-64-v3")
    set(v3 ON)
  elseif(TRUELIGHT_RT_ISA STREQUAL "baseline")
    set(v3 OFF)
  else()
    message(FATAL_ERROR "TRUELIGHT_RT_ISA is auto, x86-64-v3 or baseline, not '${TRUELIGHT_RT_ISA}'")
  endif()
  if(v3)
    target_compile_options(${target} PRIVATE -march=x86-64-v3)
    set(TRUELIGHT_RT_ISA_USED "x86-64-v3" CACHE INTERNAL "rt_reference's instruction set")
  else()
    set(TRUELIGHT_RT_ISA_USED "baseline" CACHE INTERNAL "rt_reference's instruction set")
  endif()
  message(STATUS "${target}'s instruction set: ${TRUELIGHT_RT_ISA_USED}")
endfunction()
