# The truelight command: a thin layer over the libraries (argument parsing, exit codes).
add_executable(truelight
  truelight_main.cpp
  render_command.cpp
  render_gl.cpp
  render_rt.cpp
  compare_command.cpp
  compare_inputs.cpp
  check_command.cpp
  gate_command.cpp
  grade_command.cpp
  huge_pages.cpp
  memory_budget.cpp
  provenance.cpp
  reading_search.cpp
  scene_commands.cpp
  soak.cpp
  sweep_command.cpp
  view_command.cpp
  view_stop.cpp)
target_link_libraries(truelight PRIVATE files scenes reports raster_gl rt_reference sweeps grading
                                        data_dir CLI11::CLI11 truelight_warnings)
target_compile_definitions(truelight PRIVATE TRUELIGHT_VERSION="${PROJECT_VERSION}")
# The commit a report names (docs/REPORTS.md, "Provenance"): `git describe` when configured in a
# git checkout, else the version; compiled in, so that the installed binary needs no source tree.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE TRUELIGHT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE _describe ERROR_QUIET)
if(NOT _describe EQUAL 0 OR TRUELIGHT_COMMIT STREQUAL "")
  set(TRUELIGHT_COMMIT "${PROJECT_VERSION}")
endif()
set_source_files_properties(provenance.cpp PROPERTIES
                            COMPILE_DEFINITIONS TRUELIGHT_COMMIT="${TRUELIGHT_COMMIT}")
install(TARGETS truelight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_test(NAME apps.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh
                               $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.cli PROPERTIES LABELS cpu)

# Hostile input and interruptions (docs/SECURITY.md): bad input to every subcommand (exit 2,
# nothing left behind), real signals to real processes (no temporary left, earlier outputs
# intact), and scenes with hostile names (every file inside --out, the reports escaped).
add_test(NAME apps.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/bad_input_test.sh
                                     $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.bad_input PROPERTIES LABELS cpu TIMEOUT 600)
add_test(NAME apps.signals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/signals_test.sh
                                   $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.signals PROPERTIES LABELS cpu TIMEOUT 900 COST 33)
add_test(NAME apps.planted_links
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/planted_links_test.sh
                 $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.planted_links PROPERTIES LABELS cpu TIMEOUT 600)
add_test(NAME apps.hostile_names
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/hostile_names_test.py
                 $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.hostile_names PROPERTIES LABELS gl TIMEOUT 900)
if(TRUELIGHT_SANITIZE)
  set(truelight_sanitized sanitized)
else()
  set(truelight_sanitized plain)
endif()
add_test(NAME apps.huge_pages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/huge_pages_test.sh
                                      $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR}
                                      ${truelight_sanitized})
set_tests_properties(apps.huge_pages PROPERTIES LABELS cpu TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME apps.compare_images
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/compare_images_test.sh
                 $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.compare_images PROPERTIES LABELS gl TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME apps.soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/soak_test.sh
                                $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR}
                                ${truelight_sanitized})
set_tests_properties(apps.soak PROPERTIES LABELS gl TIMEOUT 600 SKIP_RETURN_CODE 77 COST 85)
