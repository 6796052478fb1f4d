# raster_gl: the OpenGL rasterizer under test (the course's TP2), headless through EGL or in a
# GLFW window; its own shader set is in shaders/.
add_library(raster_gl STATIC
  src/egl_context.cpp
  src/gl_error.cpp
  src/texture_2d.cpp
  src/cubemap.cpp
  src/shader_program.cpp
  src/uniform_buffer.cpp
  src/gl_mesh.cpp
  src/framebuffer.cpp
  src/state_cache.cpp
  src/block_layout.cpp
  src/scene_renderer.cpp)
target_include_directories(raster_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(raster_gl PUBLIC PkgConfig::EGL PkgConfig::EPOXY shared_shading scenes reports
                                PRIVATE truelight_warnings)
target_compile_definitions(raster_gl
                           PRIVATE TRUELIGHT_RASTER_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
