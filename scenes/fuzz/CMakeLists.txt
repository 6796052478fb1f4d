# The fuzz targets of the scenes module (TRUELIGHT_FUZZ=ON; cmake/TruelightFuzzing.cmake): the
# scene loader, the PLY reader and the texture reader. The always-run tests that share their
# property are scenes/tests/robustness_test.cpp (scenes), ply_hostile_test.cpp and
# image_hostile_test.cpp (truncations and byte flips of the same kinds of seeds).
truelight_add_fuzzer(scene_loader_fuzzer
  SOURCES scene_loader_fuzzer.cpp
  LIBS scenes
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/scene.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${PROJECT_SOURCE_DIR}/scenes/street
         ${PROJECT_SOURCE_DIR}/scenes/focused)
truelight_add_fuzzer(ply_fuzzer
  SOURCES ply_fuzzer.cpp
  LIBS scenes
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/ply.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/ply_corpus)
truelight_add_fuzzer(texture_fuzzer
  SOURCES texture_fuzzer.cpp
  LIBS scenes
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/image.dict
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/texture_corpus ${PROJECT_SOURCE_DIR}/scenes/textures)
