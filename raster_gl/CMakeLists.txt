# raster_gl: the OpenGL rasterizer. For now: the headless EGL context it renders with.
add_library(raster_gl STATIC src/egl_context.cpp)
target_include_directories(raster_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(raster_gl PUBLIC PkgConfig::EGL PkgConfig::EPOXY shared_shading
                                PRIVATE truelight_warnings)
