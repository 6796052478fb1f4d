# reports: EXR error maps, statistics, the diagnosis, the report files and the gate.
add_library(reports STATIC
  src/compare.cpp
  src/diagnosis.cpp
  src/junit.cpp
  src/provenance.cpp
  src/report.cpp
  src/report_folder.cpp
  src/suite.cpp
  src/thresholds.cpp)
target_include_directories(reports PUBLIC include)
# junit.xml names the version that wrote it (a property).
set_source_files_properties(src/junit.cpp PROPERTIES
                            COMPILE_DEFINITIONS TRUELIGHT_VERSION="${PROJECT_VERSION}")
target_link_libraries(reports PUBLIC images files PRIVATE TBB::tbb nlohmann_json::nlohmann_json data_dir
                                                   truelight_warnings)

truelight_add_test(reports_compare_test LABEL cpu SOURCES tests/compare_test.cpp
                   LIBS reports nlohmann_json::nlohmann_json)
truelight_add_test(reports_ci_inputs_test LABEL cpu SOURCES tests/ci_inputs_test.cpp LIBS reports)
truelight_add_test(reports_html_test LABEL cpu SOURCES tests/html_report_test.cpp LIBS reports)
# junit.xml against reports/junit/junit.xsd with xmllint (libxml2-utils), which the test requires.
truelight_add_test(reports_junit_test LABEL cpu SOURCES tests/junit_test.cpp LIBS reports)
if(TARGET reports_junit_test)
  target_compile_definitions(reports_junit_test PRIVATE TRUELIGHT_VERSION="${PROJECT_VERSION}")
endif()

# The gate on the project's shaders (must pass with margin) and on every mutant (must fail, with
# the right diagnosis): one CTest test each, so that they run in parallel.
set(_mutants correct observer-world no-normal-matrix normalized-per-vertex gouraud no-spot-cutoff
    opening-angle-radians spot-direction-world no-attenuation no-cel cel-levels-3 no-texture
    fault-no-normal-matrix fault-lights-ignore-parent fault-stale-material fault-stale-texture
    fault-glass-unsorted fault-no-outline-stencil valid-blinn)
# A gate takes 10 to 30 s in a release build (300 s stops one that hangs); the Debug sanitizer
# build runs it about ten times slower.
if(TRUELIGHT_SANITIZE)
  set(_gate_timeout 1500)
else()
  set(_gate_timeout 300)
endif()
foreach(_mutant IN LISTS _mutants)
  add_test(NAME reports.gate.${_mutant}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/mutant_gate_test.sh
                   $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR} ${_mutant})
  set_tests_properties(reports.gate.${_mutant} PROPERTIES LABELS gl TIMEOUT ${_gate_timeout})
endforeach()

# Every junit.xml of check (pass, failure, render error) and gate valid against junit.xsd.
add_test(NAME reports.junit_schema
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/junit_schema_test.sh
                 $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(reports.junit_schema PROPERTIES LABELS gl TIMEOUT 600 SKIP_RETURN_CODE 77)

# check and gate still report a view that cannot run: broken shaders (check exit 2, gate exit
# 1), no EGL (exit 3).
add_test(NAME reports.stopped_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/stopped_report_test.sh
                 $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(reports.stopped_report PROPERTIES LABELS gl TIMEOUT 300 SKIP_RETURN_CODE 77)

# What a report and its EXRs say they were made from, read back (the EXR with OpenEXR's API).
if(BUILD_TESTING)
  add_executable(exr_attributes tests/exr_attributes.cpp)
  target_link_libraries(exr_attributes PRIVATE OpenEXR::OpenEXR nlohmann_json::nlohmann_json
                                               truelight_warnings)
  add_test(NAME reports.provenance
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/provenance_test.sh
                   $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:exr_attributes>)
  set_tests_properties(reports.provenance PROPERTIES LABELS gl TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# truelight compare and gate on bad input (reference renders only: no GL).
add_test(NAME reports.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh
                                  $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(reports.cli PROPERTIES LABELS cpu)

# The suite and thresholds loaders' fuzz targets (built with TRUELIGHT_FUZZ=ON only).
add_subdirectory(fuzz)
