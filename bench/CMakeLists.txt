# Benchmarks (Google Benchmark). Figures, machine and command: docs/PERFORMANCE.md.
add_executable(rt_visibility_bench rt_visibility_bench.cpp)
target_link_libraries(rt_visibility_bench PRIVATE rt_reference benchmark::benchmark
                                                  truelight_warnings)
target_compile_definitions(rt_visibility_bench PRIVATE TRUELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
