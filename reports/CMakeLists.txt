# reports: EXR error maps, statistics, the diagnosis, the report files and the gate.
add_library(reports STATIC src/layered_image.cpp src/render_layers.cpp)
target_include_directories(reports PUBLIC include)
target_link_libraries(reports PUBLIC OpenImageIO::OpenImageIO PRIVATE truelight_warnings)

truelight_add_test(reports_test LABEL cpu SOURCES tests/layered_image_test.cpp LIBS reports)
