# scenes: the scene model, its loader (docs/SCENE_FORMAT.md), procedural and imported meshes,
# images and mip chains, and the readers of the files a scene names (PLY models; PNG, JPEG, BMP
# and EXR images), each bounded by Limits before it allocates.
add_library(scenes STATIC
  src/bmp_decoder.cpp
  src/exr_decoder.cpp
  src/exr_header.cpp
  src/input_file.cpp
  src/jpeg_decoder.cpp
  src/json_document.cpp
  src/limits.cpp
  src/meshes.cpp
  src/ply_header.cpp
  src/ply_mesh.cpp
  src/ply_values.cpp
  src/png_decoder.cpp
  src/polygon_triangulation.cpp
  src/scene.cpp
  src/scene_info.cpp
  src/scene_loader.cpp
  src/texture_io.cpp
  src/world_transform.cpp)
target_include_directories(scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(scenes
  PUBLIC glm::glm shared_shading
  PRIVATE files png_reading nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG OpenEXR::OpenEXR
          truelight_warnings)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
