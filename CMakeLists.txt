cmake_minimum_required(VERSION 3.25)
# The project's default Release flags (-O2), as cache defaults a user can override.
if(NOT DEFINED CMAKE_USER_MAKE_RULES_OVERRIDE)
  set(CMAKE_USER_MAKE_RULES_OVERRIDE "${CMAKE_CURRENT_LIST_DIR}/cmake/TruelightFlagOverrides.cmake")
endif()
project(truelight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TRUELIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRUELIGHT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TRUELIGHT_WERROR "Treat warnings as errors" OFF)
# The tests need GoogleTest (libgtest-dev) and glslangValidator, the benchmarks Google Benchmark
# (libbenchmark-dev); a build of the tool alone: -DBUILD_TESTING=OFF -DTRUELIGHT_BUILD_BENCHMARKS=OFF.
option(BUILD_TESTING "Build the tests" ON)
option(TRUELIGHT_BUILD_BENCHMARKS "Build the benchmarks (bench/)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TruelightWarnings)
include(TruelightDependencies)
include(TruelightTesting)
include(TruelightLayering)
include(TruelightFuzzing)
include(TruelightCpuFeatures)
include(TruelightData)

if(BUILD_TESTING)
  # The longest tests carry a COST (their seconds in CI, 2 cores) so that `ctest -j` starts them
  # first on a fresh clone, where ctest has no timings of its own yet.
  enable_testing()
endif()

add_subdirectory(data_dir)
add_subdirectory(files)
add_subdirectory(png_reading)
add_subdirectory(shared_shading)
add_subdirectory(images)
add_subdirectory(scenes)
add_subdirectory(scenes/tools)
add_subdirectory(raster_gl)
add_subdirectory(rt_reference)
add_subdirectory(reports)
add_subdirectory(sweeps)
add_subdirectory(grading)
add_subdirectory(apps)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(TRUELIGHT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
include(TruelightPackaging)

truelight_check_layering()

# Every C++ and GLSL file follows .clang-format.
add_test(NAME format.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(format.clang_format PROPERTIES LABELS cpu)

# The tool configures without the test and benchmark libraries; the Release flags are the user's.
add_test(NAME cmake.configure_options
         COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/tests/configure_options_test.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER})
set_tests_properties(cmake.configure_options PROPERTIES LABELS cpu TIMEOUT 300)
