# truelight_add_test(NAME LABEL cpu|gl SOURCES ... LIBS ...)
# Builds one GoogleTest binary and registers each of its tests with CTest under LABEL.
# `cpu` tests need no GL; `gl` tests need an EGL context and skip (GTEST_SKIP, with the reason)
# where none can be made.
include(GoogleTest)
function(truelight_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL MATCHES "^(cpu|gl)$")
    message(FATAL_ERROR "truelight_add_test(${name}): LABEL must be cpu or gl")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main truelight_warnings)
  target_compile_definitions(${name} PRIVATE TRUELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
