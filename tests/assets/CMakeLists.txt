# The asset street (scripts/make_asset_scene.py): Blender-like PLY models and large
# non-power-of-two photographic textures, generated into the build folder (about 4 MB, the same
# bytes on every run), and the gate over it with our shaders.
set(assets_dir ${CMAKE_BINARY_DIR}/assets)
add_custom_command(
  OUTPUT ${assets_dir}/assets.json ${assets_dir}/suite.json
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/make_asset_scene.py ${assets_dir}
          --thresholds ${PROJECT_SOURCE_DIR}/tests/suite/thresholds.json
  DEPENDS ${PROJECT_SOURCE_DIR}/scripts/make_asset_scene.py
          ${PROJECT_SOURCE_DIR}/tests/suite/thresholds.json
  COMMENT "Generating the asset street")
add_custom_target(truelight_assets ALL DEPENDS ${assets_dir}/assets.json ${assets_dir}/suite.json)

add_test(NAME assets.gate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/assets_gate_test.sh $<TARGET_FILE:truelight>
                 ${assets_dir}/suite.json)
set_tests_properties(assets.gate PROPERTIES LABELS gl TIMEOUT 900 COST 40)
