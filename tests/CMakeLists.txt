# tests: checks that span modules.

# The GLSL build of the shared lighting (a vertex shader captured by transform feedback, OpenGL
# 3.3, on the EGL context) against its C++ build, over the same cases
# (shared_shading/tests/parity_kernel.glsl).
truelight_add_test(shading_parity_test LABEL gl
                   SOURCES shading_parity_test.cpp
                   LIBS raster_gl shared_shading_parity_kernel)
add_subdirectory(assets)

# Student-style shader sets (tests/student_sets/sets.json): every accepted reading of the
# statement passes the gate's suite, a deviation from an explicit point mixed into one fails with
# its cause. One CTest test per set, made in the build folder at test time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/student_sets/sets.json _shader_sets)
string(JSON _set_count LENGTH "${_shader_sets}" sets)
math(EXPR _last "${_set_count} - 1")
foreach(_i RANGE ${_last})
  string(JSON _set GET "${_shader_sets}" sets ${_i} name)
  # A set marked "pending" is one the gate does not judge right yet (its reason in sets.json, the
  # list in tests/student_sets/README.md): not registered, so CI stays a statement of what holds.
  string(JSON _pending ERROR_VARIABLE _no_pending GET "${_shader_sets}" sets ${_i} pending)
  if(NOT _no_pending)
    continue()
  endif()
  add_test(NAME student_sets.${_set}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/student_sets/shader_set_test.sh
                   $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/student_sets ${_set})
  set_tests_properties(student_sets.${_set} PROPERTIES LABELS gl TIMEOUT 600)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/student_sets/sets.json)
