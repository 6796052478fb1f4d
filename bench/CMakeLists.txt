# Benchmarks (Google Benchmark). Figures, machine and command: docs/PERFORMANCE.md.
add_executable(rt_visibility_bench rt_visibility_bench.cpp)
target_link_libraries(rt_visibility_bench PRIVATE rt_reference benchmark::benchmark
                                                  truelight_warnings)
target_compile_definitions(rt_visibility_bench PRIVATE TRUELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The rasterizer's street frame against one full-screen pass of the same shader and lights.
add_executable(raster_frame_bench raster_frame_bench.cpp)
target_link_libraries(raster_frame_bench PRIVATE raster_gl benchmark::benchmark truelight_warnings)
target_compile_definitions(raster_frame_bench PRIVATE TRUELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The reference's precision against a rasterizer render, on its stable pixels.
add_executable(rt_layer_diff rt_layer_diff.cpp)
target_link_libraries(rt_layer_diff PRIVATE reports truelight_warnings)

# The full shaded reference frame next to the visibility pass.
add_executable(rt_reference_bench rt_reference_bench.cpp)
target_link_libraries(rt_reference_bench PRIVATE rt_reference benchmark::benchmark
                                                 truelight_warnings)
target_compile_definitions(rt_reference_bench PRIVATE TRUELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The comparison of a 1280x720 view with its report files against OpenImageIO's idiff.
add_executable(reports_compare_bench reports_compare_bench.cpp)
target_link_libraries(reports_compare_bench PRIVATE reports rt_reference scenes benchmark::benchmark
                                                    OpenImageIO::OpenImageIO TBB::tbb
                                                    truelight_warnings)
target_compile_definitions(reports_compare_bench PRIVATE TRUELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
