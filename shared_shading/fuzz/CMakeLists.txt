# The GLSL include resolver's fuzz target (TRUELIGHT_FUZZ=ON; cmake/TruelightFuzzing.cmake), and
# the always-run test of its body over the corpus.
truelight_add_fuzzer(glsl_includes_fuzzer
  SOURCES glsl_includes_fuzzer.cpp
  LIBS shared_shading
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/glsl_includes.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
truelight_add_test(glsl_includes_regression_test LABEL cpu
                   SOURCES glsl_includes_regression_test.cpp LIBS shared_shading)
