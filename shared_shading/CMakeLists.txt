# shared_shading: the lighting math, written once in GLSL-and-C++ files (glsl/), the C++ headers
# that compile them with GLM (include/), and the loader that hands them to GL drivers.
add_library(shared_shading STATIC src/glsl_source.cpp)
# glsl/ is an include directory too: C++ includes "truelight/shading/lighting.glsl" from the same
# place the GLSL loader reads it (shadingGlslDir()).
target_include_directories(shared_shading PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/glsl)
target_compile_features(shared_shading PUBLIC cxx_std_20)
target_link_libraries(shared_shading PUBLIC glm::glm PRIVATE data_dir truelight_warnings)

# Prints a shader flattened by the loader (what the driver receives).
add_executable(truelight_glsl_flatten tools/glsl_flatten.cpp)
target_link_libraries(truelight_glsl_flatten PRIVATE shared_shading truelight_warnings)

truelight_add_test(shared_shading_test LABEL cpu
                   SOURCES tests/lighting_test.cpp tests/uniforms_test.cpp
                           tests/glsl_source_test.cpp
                   LIBS shared_shading)

# The include resolver's fuzz target and its always-run corpus test.
add_subdirectory(fuzz)

# Every .glsl must also be valid GLSL: flatten a shader of each stage that includes them all and
# run glslangValidator (the reference front end) on it.
set(TRUELIGHT_SHADING_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR}/tests)
foreach(shader glslang_check.frag glslang_check.vert parity_kernel.vert)
  string(REPLACE "." "_" check_name "shading_glslang_${shader}")
  add_test(NAME ${check_name}
           COMMAND ${CMAKE_COMMAND} -DFLATTEN=$<TARGET_FILE:truelight_glsl_flatten>
                   -DVALIDATOR=${GLSLANG_VALIDATOR} -DSHADER=${TRUELIGHT_SHADING_TEST_DIR}/${shader}
                   -DINCLUDE_DIRS=${CMAKE_CURRENT_SOURCE_DIR}/glsl
                   -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${shader}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_glsl.cmake)
  set_tests_properties(${check_name} PROPERTIES LABELS cpu)
endforeach()

# The parity test's shared kernel (tests/parity_kernel.glsl, .vert), for tests/shading_parity_test.
add_library(shared_shading_parity_kernel INTERFACE)
target_include_directories(shared_shading_parity_kernel INTERFACE ${TRUELIGHT_SHADING_TEST_DIR})
target_compile_definitions(shared_shading_parity_kernel
                           INTERFACE TRUELIGHT_PARITY_KERNEL_DIR="${TRUELIGHT_SHADING_TEST_DIR}")
target_link_libraries(shared_shading_parity_kernel INTERFACE shared_shading)
