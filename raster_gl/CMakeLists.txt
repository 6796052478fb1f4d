# raster_gl: the OpenGL rasterizer under test (the course's TP2), headless through EGL or in a
# GLFW window; its own shader set is in shaders/.
add_library(raster_gl STATIC
  src/egl_context.cpp
  src/gl_error.cpp
  src/gl_limits.cpp
  src/fragment_outputs.cpp
  src/texture_2d.cpp
  src/cubemap.cpp
  src/shader_program.cpp
  src/uniform_buffer.cpp
  src/gl_mesh.cpp
  src/framebuffer.cpp
  src/state_cache.cpp
  src/block_layout.cpp
  src/program_interface.cpp
  src/fault.cpp
  src/scene_renderer.cpp
  src/render_time_limit.cpp
  src/viewer.cpp)
target_include_directories(raster_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# GLFW and Dear ImGui are for the window (viewer.cpp) only; the headless path never calls them.
target_link_libraries(raster_gl PUBLIC PkgConfig::EGL PkgConfig::EPOXY shared_shading scenes images
                                PRIVATE PkgConfig::GLFW PkgConfig::IMGUI data_dir truelight_warnings)

truelight_add_test(raster_gl_test LABEL gl
                   SOURCES tests/frame_test.cpp tests/interface_test.cpp tests/texture_test.cpp
                           tests/scenes_test.cpp
                   LIBS raster_gl)

# Every shader of our set is valid GLSL for the reference front end (glslangValidator), once
# flattened by the loader (the stage comes from the flattened file's extension).
foreach(shader phong edge sky)
  foreach(stage vs fs)
    set(ext vert)
    if(stage STREQUAL "fs")
      set(ext frag)
    endif()
    add_test(NAME raster_gl.glslang.${shader}.${stage}
             COMMAND ${CMAKE_COMMAND} -DFLATTEN=$<TARGET_FILE:truelight_glsl_flatten>
                     -DVALIDATOR=${GLSLANG_VALIDATOR}
                     -DSHADER=${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}.${stage}.glsl
                     -DINCLUDE_DIRS=${PROJECT_SOURCE_DIR}/shared_shading/glsl
                     -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${shader}.${ext}
                     -P ${PROJECT_SOURCE_DIR}/shared_shading/cmake/check_glsl.cmake)
    set_tests_properties(raster_gl.glslang.${shader}.${stage} PROPERTIES LABELS cpu)
  endforeach()
endforeach()

# The command from the outside: outputs, exit codes 2 and 3, no file on failure.
add_test(NAME raster_gl.render_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/render_cli_test.sh $<TARGET_FILE:truelight>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(raster_gl.render_cli PROPERTIES LABELS gl SKIP_RETURN_CODE 77)

# The render time limit: an endless shader stopped, the gate going on (real processes).
add_test(NAME raster_gl.render_timeout_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/render_timeout_cli_test.sh
                 $<TARGET_FILE:truelight> ${PROJECT_SOURCE_DIR})
set_tests_properties(raster_gl.render_timeout_cli PROPERTIES LABELS gl SKIP_RETURN_CODE 77
                                                               COST 37)

# OpenGL 3.3 core is enough: every GL entry point the programs call is 3.3 core (or KHR_debug's,
# behind its check), read from the programs (nm) and the Khronos core header.
find_file(TRUELIGHT_GLCOREARB_H GL/glcorearb.h REQUIRED)
add_test(NAME raster_gl.gl33_entry_points
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/gl33_entry_points_test.py
                 ${TRUELIGHT_GLCOREARB_H} $<TARGET_FILE:raster_gl> $<TARGET_FILE:truelight>
                 $<TARGET_FILE:raster_gl_test> $<TARGET_FILE:shading_parity_test>)
set_tests_properties(raster_gl.gl33_entry_points PROPERTIES LABELS cpu)

truelight_add_test(raster_gl_cpu_test LABEL cpu
                   SOURCES tests/fault_test.cpp tests/gl_limits_test.cpp
                           tests/render_time_limit_test.cpp
                   LIBS raster_gl)

# The window under Xvfb (needs the truelight command).
truelight_add_test(raster_gl_view_test LABEL gl SOURCES tests/view_test.cpp LIBS images)
if(BUILD_TESTING)
  target_compile_definitions(raster_gl_view_test PRIVATE TRUELIGHT_BINARY="$<TARGET_FILE:truelight>")
  add_dependencies(raster_gl_view_test truelight)
endif()
