add_library(scenes INTERFACE)
target_include_directories(scenes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(scenes INTERFACE glm::glm)
