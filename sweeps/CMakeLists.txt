# sweeps: `truelight sweep` — speed against accuracy and stability sweeps of the renderers, their
# results.json and charts (charts.py, matplotlib).
add_library(sweeps STATIC
  src/config.cpp
  src/image_error.cpp
  src/progress.cpp
  src/report_section.cpp
  src/runner.cpp
  src/sweep_inputs.cpp)
target_include_directories(sweeps PUBLIC include)
target_link_libraries(sweeps PUBLIC nlohmann_json::nlohmann_json reports scenes files
                             PRIVATE raster_gl rt_reference data_dir truelight_warnings)

truelight_add_test(sweeps_test LABEL cpu SOURCES tests/config_test.cpp tests/image_error_test.cpp
                   tests/report_section_test.cpp LIBS sweeps)

# The tiny configuration end to end through the truelight command: results.json, the SVG and PNG
# charts, index.html. Exit 77 (skipped) where no EGL context can be made.
add_test(NAME sweeps.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/sweep_end_to_end_test.sh
                 $<TARGET_FILE:truelight> ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(sweeps.end_to_end PROPERTIES LABELS gl TIMEOUT 300 SKIP_RETURN_CODE 77)

# The configuration reader's fuzz target (built with TRUELIGHT_FUZZ=ON only).
add_subdirectory(fuzz)
