# tests: checks that span modules.

# The GLSL build of the shared lighting (a vertex shader captured by transform feedback, OpenGL
# 3.3, on the EGL context) against its C++ build, over the same cases
# (shared_shading/tests/parity_kernel.glsl).
truelight_add_test(shading_parity_test LABEL gl
                   SOURCES shading_parity_test.cpp
                   LIBS raster_gl shared_shading_parity_kernel)
add_subdirectory(assets)
