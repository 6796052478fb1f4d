# reports: EXR error maps, statistics, the diagnosis, the report files and the gate.
add_library(reports STATIC
  src/layered_image.cpp
  src/render_layers.cpp
  src/compare.cpp
  src/diagnosis.cpp
  src/report.cpp
  src/suite.cpp
  src/thresholds.cpp)
target_include_directories(reports PUBLIC include)
target_link_libraries(reports PUBLIC OpenImageIO::OpenImageIO PRIVATE nlohmann_json::nlohmann_json
                                                                      truelight_warnings)

target_compile_definitions(reports PRIVATE TRUELIGHT_SUITE_DIR="${PROJECT_SOURCE_DIR}/tests/suite")

truelight_add_test(reports_test LABEL cpu SOURCES tests/layered_image_test.cpp LIBS reports)
