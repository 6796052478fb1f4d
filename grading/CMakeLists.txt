# grading: `truelight grade` without the renderers — submissions (zip archives read as untrusted
# input with libzip, folders), the rule that finds a shader set in them, the criteria table, the
# probe set, the verdict rules, the reference cache, and the per-submission and class reports
# and their merge. apps/grade_command.cpp runs the probes (apps::checkView) and hands the
# results here; cmake/TruelightLayering.cmake checks that this library reaches no renderer.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)

add_library(grading STATIC
  src/archive.cpp
  src/class_summary.cpp
  src/content_hash.cpp
  src/criteria.cpp
  src/evidence.cpp
  src/output_files.cpp
  src/probe_set.cpp
  src/render_cache.cpp
  src/set_interface.cpp
  src/shader_folder.cpp
  src/submission.cpp
  src/submission_report.cpp
  src/temp_dir.cpp
  src/verdict.cpp)
target_include_directories(grading PUBLIC include)
target_link_libraries(grading PUBLIC reports scenes images
                              PRIVATE data_dir files PkgConfig::LIBZIP OpenSSL::Crypto ZLIB::ZLIB nlohmann_json::nlohmann_json
                                      truelight_warnings)

truelight_add_test(grading_test LABEL cpu
                   SOURCES tests/archive_test.cpp tests/render_cache_test.cpp tests/set_interface_test.cpp
                           tests/shader_folder_test.cpp tests/submission_test.cpp
                           tests/summary_test.cpp tests/verdict_test.cpp tests/zip_writer.cpp
                   LIBS grading PkgConfig::LIBZIP)

# `truelight grade` end to end: a small class (folders, zips, broken ones), --require, shards
# and --merge, and the summary's links in headless Chromium. Exit 77: no EGL here.
add_test(NAME grading.cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/grade_cli_test.sh $<TARGET_FILE:truelight>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(grading.cli PROPERTIES LABELS gl TIMEOUT 1200 SKIP_RETURN_CODE 77
                                             COST 65)

# Student-style sets whose interfaces differ (tests/student_sets/interfaces/): spot arrays of 8
# and 12, renamed blocks, samplers and attributes, the course's starter, a set that does not
# compile; through the gate and grade (docs/GRADING.md, "Interfaces"). Exit 77: no EGL here.
add_test(NAME grading.interfaces
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/interfaces_test.sh $<TARGET_FILE:truelight>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(grading.interfaces PROPERTIES LABELS gl TIMEOUT 1200 SKIP_RETURN_CODE 77
                                                   COST 40)

truelight_add_fuzzer(archive_reader_fuzzer
  SOURCES fuzz/archive_reader_fuzzer.cpp
  LIBS grading
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)

# The probe/criterion matrix: every mutant of tests/mutants fails exactly the criterion it
# breaks. The shader mutants in one run (they share the references in memory), each raster
# fault in its own (a fault applies to a whole run). Not in sanitizer builds: it checks the
# verdicts, which grading.cli's class already runs there, and would take half an hour.
if(NOT TRUELIGHT_SANITIZE)
set(_matrix shaders fault-no-normal-matrix fault-lights-ignore-parent fault-stale-material
    fault-stale-texture fault-glass-unsorted fault-no-outline-stencil)
foreach(_group IN LISTS _matrix)
  add_test(NAME grading.matrix.${_group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/mutant_matrix_test.sh
                   $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR} ${_group})
  set_tests_properties(grading.matrix.${_group} PROPERTIES LABELS gl TIMEOUT 1800
                                                           SKIP_RETURN_CODE 77 COST 25)
endforeach()
# 13 mutants through 22 probes: 310 s, the longest test by far; started first by ctest -j.
set_tests_properties(grading.matrix.shaders PROPERTIES COST 310)
endif()
