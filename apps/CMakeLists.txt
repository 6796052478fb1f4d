# The truelight command: a thin layer over the libraries (argument parsing, exit codes).
add_executable(truelight
  truelight_main.cpp
  render_command.cpp
  render_gl.cpp
  render_rt.cpp
  compare_command.cpp
  check_command.cpp
  gate_command.cpp
  reading_search.cpp
  scene_commands.cpp
  sweep_command.cpp
  view_command.cpp)
target_link_libraries(truelight PRIVATE scenes reports raster_gl rt_reference sweeps CLI11::CLI11
                                        truelight_warnings)
target_compile_definitions(truelight PRIVATE TRUELIGHT_VERSION="${PROJECT_VERSION}")

add_test(NAME apps.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh
                               $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.cli PROPERTIES LABELS cpu)
