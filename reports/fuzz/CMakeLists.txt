# The suite and thresholds loaders' fuzz targets (TRUELIGHT_FUZZ=ON; cmake/TruelightFuzzing.cmake).
# The always-run test that shares their bodies is reports/tests/ci_inputs_test.cpp.
truelight_add_fuzzer(suite_fuzzer
  SOURCES suite_fuzzer.cpp
  LIBS reports
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/ci_inputs.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/suite ${PROJECT_SOURCE_DIR}/tests/suite)
truelight_add_fuzzer(thresholds_fuzzer
  SOURCES thresholds_fuzzer.cpp
  LIBS reports
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/ci_inputs.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/thresholds)
