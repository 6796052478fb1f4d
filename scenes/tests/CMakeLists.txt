truelight_add_test(scenes_test LABEL cpu
  SOURCES
    fuzz_findings_test.cpp
    image_decoders_test.cpp
    image_hostile_test.cpp
    image_writers.cpp
    loader_test.cpp
    meshes_test.cpp
    ply_files_test.cpp
    ply_hostile_test.cpp
    project_scenes_test.cpp
    robustness_test.cpp
    scene_files_test.cpp
    scene_limits_test.cpp
    scene_info_test.cpp
    test_scenes.cpp
    texture_io_test.cpp
    world_transform_test.cpp
  LIBS scenes truelight_test_support OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG)
target_include_directories(scenes_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                               ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz)
