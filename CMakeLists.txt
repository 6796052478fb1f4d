cmake_minimum_required(VERSION 3.25)
project(truelight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Release is -O2: GCC 12's -O3 reports -Wstringop-overflow and -Wrestrict inside libstdc++'s
# inlined algorithms on correct code (false positives fixed in GCC 13). rt_reference alone is
# built at -O3 (its CMakeLists.txt: measured, and warning-free); docs/PERFORMANCE.md says which
# figures were measured how.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TRUELIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRUELIGHT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TRUELIGHT_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TruelightWarnings)
include(TruelightDependencies)
include(TruelightTesting)
include(TruelightLayering)
include(TruelightFuzzing)

enable_testing()

add_subdirectory(files)
add_subdirectory(shared_shading)
add_subdirectory(images)
add_subdirectory(scenes)
add_subdirectory(scenes/tools)
add_subdirectory(raster_gl)
add_subdirectory(rt_reference)
add_subdirectory(reports)
add_subdirectory(sweeps)
add_subdirectory(apps)
add_subdirectory(tests)
add_subdirectory(bench)

truelight_check_layering()

# Every C++ and GLSL file follows .clang-format.
add_test(NAME format.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(format.clang_format PROPERTIES LABELS cpu)
