# The scene loader's fuzz target (clang and TRUELIGHT_FUZZ=ON only; see README.md). The
# always-run mutation test that shares its body is scenes/tests/robustness_test.cpp.
if(NOT TRUELIGHT_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TRUELIGHT_FUZZ=ON needs clang: configure with CC=clang CXX=clang++")
endif()

add_executable(scene_loader_fuzzer scene_loader_fuzzer.cpp)
target_link_libraries(scene_loader_fuzzer PRIVATE scenes truelight_warnings)
target_compile_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)

# 20 s of fuzzing over the seed corpus and the project's scenes. New inputs go to a folder in the
# build tree (libFuzzer writes to its first corpus folder), findings next to it.
set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-work)
add_test(NAME scenes.fuzz_corpus_setup COMMAND ${CMAKE_COMMAND} -E make_directory ${work})
set_tests_properties(scenes.fuzz_corpus_setup PROPERTIES FIXTURES_SETUP scenes_fuzz_corpus)
add_test(NAME scenes.fuzz_scene_loader
         COMMAND scene_loader_fuzzer -max_total_time=20 -timeout=10 -rss_limit_mb=2048
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/scene.dict
                 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
                 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                 ${PROJECT_SOURCE_DIR}/scenes/street ${PROJECT_SOURCE_DIR}/scenes/focused)
set_tests_properties(scenes.fuzz_scene_loader PROPERTIES LABELS cpu TIMEOUT 120
                     FIXTURES_REQUIRED scenes_fuzz_corpus)
