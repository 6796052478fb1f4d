# The generator of the street scene's textures (committed under scenes/textures/).
add_executable(make_textures make_textures.cpp)
target_link_libraries(make_textures PRIVATE OpenImageIO::OpenImageIO truelight_warnings)

# Regenerates every texture and checks that each matches the committed file texel for texel.
add_test(NAME scenes.textures_match_generator
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_textures.sh $<TARGET_FILE:make_textures>
                 ${PROJECT_SOURCE_DIR}/scenes/textures)
set_tests_properties(scenes.textures_match_generator PROPERTIES LABELS cpu)

# The committed street scene is exactly what its generator writes.
add_test(NAME scenes.street_matches_generator
         COMMAND bash -c "out=$(mktemp) && python3 '${PROJECT_SOURCE_DIR}/scripts/make_street_scene.py' \"$out\" && cmp \"$out\" '${PROJECT_SOURCE_DIR}/scenes/street/street.json'; rc=$?; rm -f \"$out\"; exit $rc")
set_tests_properties(scenes.street_matches_generator PROPERTIES LABELS cpu)
