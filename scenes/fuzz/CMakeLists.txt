# The scene loader's fuzz target (TRUELIGHT_FUZZ=ON; cmake/TruelightFuzzing.cmake). The always-run
# mutation test that shares its body is scenes/tests/robustness_test.cpp.
truelight_add_fuzzer(scene_loader_fuzzer
  SOURCES scene_loader_fuzzer.cpp
  LIBS scenes
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/scene.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${PROJECT_SOURCE_DIR}/scenes/street
         ${PROJECT_SOURCE_DIR}/scenes/focused)
