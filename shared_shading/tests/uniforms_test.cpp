// The std140 layout is checked at compile time (uniforms.hpp); this prints it for the log and
// checks it again at run time, so a failure shows every offset at once.
#include "truelight/shading/uniforms.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <iostream>

namespace truelight::shading {
namespace {

#define TRUELIGHT_PRINT_OFFSET(Type, member) \
  std::cout << "  " #Type "::" #member " at " << offsetof(Type, member) << "\n"

TEST(Std140, OffsetsAndSizes) {
  TRUELIGHT_PRINT_OFFSET(Material, emission);
  TRUELIGHT_PRINT_OFFSET(Material, ambient);
  TRUELIGHT_PRINT_OFFSET(Material, diffuse);
  TRUELIGHT_PRINT_OFFSET(Material, specular);
  TRUELIGHT_PRINT_OFFSET(Material, shininess);
  TRUELIGHT_PRINT_OFFSET(DirectionalLight, direction);
  TRUELIGHT_PRINT_OFFSET(SpotLight, position);
  TRUELIGHT_PRINT_OFFSET(SpotLight, direction);
  TRUELIGHT_PRINT_OFFSET(SpotLight, exponent);
  TRUELIGHT_PRINT_OFFSET(SpotLight, openingAngle);
  TRUELIGHT_PRINT_OFFSET(LightingBlock, spotLights);
  std::cout << "  sizeof Material " << sizeof(Material) << ", DirectionalLight "
            << sizeof(DirectionalLight) << ", SpotLight " << sizeof(SpotLight) << ", MaterialBlock "
            << sizeof(MaterialBlock) << ", LightingBlock " << sizeof(LightingBlock) << "\n";
  EXPECT_EQ(offsetof(Material, shininess), 60u);
  EXPECT_EQ(offsetof(SpotLight, exponent), 76u);
  EXPECT_EQ(offsetof(SpotLight, openingAngle), 80u);
  EXPECT_EQ(offsetof(LightingBlock, spotLights), 64u);
  EXPECT_EQ(sizeof(SpotLight), 96u);
  EXPECT_EQ(sizeof(Material), 64u);
  EXPECT_EQ(sizeof(MaterialBlock), 64u);
  EXPECT_EQ(sizeof(LightingBlock), 1600u);
  LightingBlock block{};
  EXPECT_EQ(
      reinterpret_cast<char*>(&block.spotLights[1]) - reinterpret_cast<char*>(&block.spotLights[0]),
      96);
}

TEST(Std140, BindingsAndLimits) {
  EXPECT_EQ(kMaterialBlockBinding, 0);
  EXPECT_EQ(kLightingBlockBinding, 1);
  EXPECT_EQ(kMaxSpotLights, 16);
}

}  // namespace
}  // namespace truelight::shading
