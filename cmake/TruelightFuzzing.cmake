# libFuzzer targets (TRUELIGHT_FUZZ=ON, clang only). Every library of such a build is compiled
# with coverage instrumentation and the sanitizers the fuzzers run with; the fuzz build folder
# builds only the fuzz targets (scripts/test.sh), so nothing else pays for it.
if(TRUELIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TRUELIGHT_FUZZ=ON needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
  # Every fuzz target: `cmake --build build-fuzz --target truelight_fuzzers`.
  add_custom_target(truelight_fuzzers)
endif()

# truelight_add_fuzzer(NAME SOURCES src... LIBS lib... [CORPUS dir...] [DICT file] [SECONDS n])
# Builds the libFuzzer target NAME and registers the CTest test fuzz.NAME (label fuzz): SECONDS
# (default 20) of fuzzing over the CORPUS folders. New inputs go to a folder in the build tree
# (libFuzzer writes to its first corpus folder), findings (crash-*, leak-*, timeout-*) next to it.
# Nothing happens unless TRUELIGHT_FUZZ is on.
function(truelight_add_fuzzer name)
  if(NOT TRUELIGHT_FUZZ)
    return()
  endif()
  cmake_parse_arguments(ARG "" "DICT;SECONDS" "SOURCES;LIBS;CORPUS" ${ARGN})
  if(NOT ARG_SECONDS)
    set(ARG_SECONDS 20)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} truelight_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(truelight_fuzzers ${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}-corpus)
  set(dict "")
  if(ARG_DICT)
    set(dict -dict=${ARG_DICT})
  endif()
  add_test(NAME fuzz.${name}.setup COMMAND ${CMAKE_COMMAND} -E make_directory ${work})
  set_tests_properties(fuzz.${name}.setup PROPERTIES FIXTURES_SETUP ${name}_corpus LABELS fuzz)
  math(EXPR timeout "${ARG_SECONDS} * 3 + 60")
  add_test(NAME fuzz.${name}
           COMMAND ${name} -max_total_time=${ARG_SECONDS} -timeout=10 -rss_limit_mb=2048 ${dict}
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${work} ${ARG_CORPUS})
  # A target two folders below the build folder (sweeps/fuzz/...) would look for the data folder
  # at the wrong depth; readers that ask data_dir (the default suite of a sweep config) get the
  # build's.
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout}
                                               FIXTURES_REQUIRED ${name}_corpus
                                               ENVIRONMENT "TRUELIGHT_DATA_DIR=${TRUELIGHT_BUILD_DATADIR}")
endfunction()
