# The sweep configuration reader's fuzz target (TRUELIGHT_FUZZ=ON; cmake/TruelightFuzzing.cmake).
# It compiles config.cpp alone (with reports for the thresholds), not the sweeps library, which
# links both renderers. The always-run test that shares its body is sweeps/tests/config_test.cpp.
truelight_add_fuzzer(sweep_config_fuzzer
  SOURCES sweep_config_fuzzer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../src/config.cpp
  LIBS reports files
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/sweep_config.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/../configs)
if(TRUELIGHT_FUZZ)
  target_include_directories(sweep_config_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../include)
endif()
