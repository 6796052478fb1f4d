# rt_reference: the Embree ray caster that computes the ground truth on its own path.
add_library(rt_reference STATIC
  src/camera_model.cpp
  src/edge_pass.cpp
  src/embree_device.cpp
  src/fragment_readings.cpp
  src/frame_setup.cpp
  src/hypothesis.cpp
  src/light_rig.cpp
  src/near_misses.cpp
  src/output_strips.cpp
  src/packet_pass.cpp
  src/packet_tracer.cpp
  src/primary_visibility.cpp
  src/ray_scene.cpp
  src/readings.cpp
  src/reference_renderer.cpp
  src/screen_plane.cpp
  src/spot_cull.cpp
  src/texture_sampler.cpp
  src/tile_cover.cpp
  src/uniform_neighbourhoods.cpp)
target_include_directories(rt_reference PUBLIC include)
# -O3 here only (the project is -O2: cmake/TruelightFlagOverrides.cmake): measured on the shaded frame,
# 1 thread, interleaved, 371 -> 314 ms, output identical bit for bit on the 25 check views (no
# -ffast-math: vectorizing does not reorder floating-point sums), and GCC 12 warns on none of
# this module's code at -O3.
target_compile_options(rt_reference PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
# -ffp-contract=off keeps every multiply and add rounded on its own, as the baseline ISA (which
# has no FMA) computes them: the output is the same bit for bit with x86-64-v3, which the build
# machine's CPU may add (TRUELIGHT_RT_ISA, cmake/TruelightCpuFeatures.cmake;
# scripts/check-isa-identity.sh, run by test.sh; with contraction allowed it differs on every view
# it renders).
target_compile_options(rt_reference PRIVATE -ffp-contract=off)
truelight_target_isa(rt_reference)
target_link_libraries(rt_reference PUBLIC scenes images shared_shading embree TBB::tbb glm::glm
                                   PRIVATE truelight_warnings)

truelight_add_test(rt_reference_test LABEL cpu
  SOURCES tests/camera_model_test.cpp tests/primary_visibility_test.cpp
          tests/hypothesis_test.cpp tests/reference_renderer_test.cpp tests/spot_cull_test.cpp
          tests/screen_plane_test.cpp tests/texture_sampler_test.cpp
          tests/packet_tracer_test.cpp tests/readings_test.cpp tests/tile_cover_test.cpp
          tests/uniform_neighbourhoods_test.cpp tests/exact_geometry_test.cpp
          tests/near_plane_clipping_test.cpp tests/lod_bounds_test.cpp
          tests/lighting_mask_test.cpp tests/frame_setup_test.cpp tests/output_strips_test.cpp
  LIBS rt_reference)
if(TARGET rt_reference_test)
  # The pieces' own tests include the private headers of src/ (frame.hpp and those beside it),
  # and compile their inline code as the library does.
  target_include_directories(rt_reference_test PRIVATE src)
  target_compile_options(rt_reference_test PRIVATE -ffp-contract=off)
endif()
