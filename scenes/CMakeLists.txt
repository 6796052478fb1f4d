# scenes: the scene model, its loader (docs/SCENE_FORMAT.md), procedural and imported meshes,
# images and mip chains.
add_library(scenes STATIC
  src/json_document.cpp
  src/meshes.cpp
  src/ply_check.cpp
  src/scene.cpp
  src/scene_info.cpp
  src/scene_loader.cpp
  src/texture_io.cpp
  src/world_transform.cpp)
target_include_directories(scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(scenes
  PUBLIC glm::glm shared_shading
  PRIVATE nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO assimp::assimp truelight_warnings)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
