// Texture2D as the scene set-up uses it (E2, E3): level 0 at construction, then the sampler's
// filtering, wrapping and the CPU-built mip chain, texel for texel.
#include "gl_test_support.hpp"
#include "truelight/raster_gl/gl_limits.hpp"
#include "truelight/raster_gl/texture_2d.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::raster_gl::testing {
namespace {

class TextureTest : public GlTest {};

// Read back through the 2D binding (OpenGL 3.3 has no direct state access).
GLint parameter(GLuint texture, GLenum name) {
  GLint value = 0;
  glBindTexture(GL_TEXTURE_2D, texture);
  glGetTexParameteriv(GL_TEXTURE_2D, name, &value);
  glBindTexture(GL_TEXTURE_2D, 0);
  return value;
}

std::vector<float> texels(GLuint texture, GLint level, std::size_t count) {
  std::vector<float> back(count);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_FLOAT, back.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return back;
}

scenes::Image gradient(int width, int height) {
  scenes::Image image;
  image.width = width;
  image.height = height;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.texels.insert(image.texels.end(),
                          {x / float(width), y / float(height), 0.25f, 1.0f - x * 0.01f});
    }
  }
  return image;
}

TEST_F(TextureTest, ConstructorUploadsLevelZeroOnly) {
  const scenes::Image image = gradient(8, 4);
  const Texture2D texture(image, "gradient");
  EXPECT_EQ(parameter(texture.id(), GL_TEXTURE_MAX_LEVEL), 0);
  EXPECT_EQ(texels(texture.id(), 0, image.texels.size()), image.texels)
      << "RGBA32F keeps the texels exactly, row 0 first";
}

TEST_F(TextureTest, SamplerSettingsAndMipChain) {
  const std::vector<scenes::Image> chain = scenes::buildMipChain(gradient(8, 4));
  Texture2D texture(chain[0], "mipmapped");
  texture.setFiltering(scenes::Filter::Nearest);
  texture.setWrap(scenes::Wrap::Repeat);
  texture.enableMipmap(chain);
  texture.setLodBias(-0.5f);
  EXPECT_EQ(parameter(texture.id(), GL_TEXTURE_MAG_FILTER), GL_NEAREST);
  EXPECT_EQ(parameter(texture.id(), GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  EXPECT_EQ(parameter(texture.id(), GL_TEXTURE_WRAP_S), GL_REPEAT);
  EXPECT_EQ(parameter(texture.id(), GL_TEXTURE_WRAP_T), GL_REPEAT);
  EXPECT_EQ(parameter(texture.id(), GL_TEXTURE_MAX_LEVEL), static_cast<GLint>(chain.size() - 1));
  GLfloat bias = 0.0f;
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &bias);
  glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(bias, -0.5f);
  for (std::size_t level = 1; level < chain.size(); ++level) {
    EXPECT_EQ(texels(texture.id(), static_cast<GLint>(level), chain[level].texels.size()),
              chain[level].texels)
        << "level " << level << " is not the CPU chain's";
  }

  Texture2D linear(chain[0], "linear");
  linear.setFiltering(scenes::Filter::Linear);
  linear.setWrap(scenes::Wrap::ClampToEdge);
  linear.enableMipmap(chain);
  EXPECT_EQ(parameter(linear.id(), GL_TEXTURE_MIN_FILTER), GL_LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(parameter(linear.id(), GL_TEXTURE_WRAP_S), GL_CLAMP_TO_EDGE);
}

// A 1x1 texture's full mip chain is its level 0 alone: mipmapped, it is complete and samples
// its texel.
TEST_F(TextureTest, OneTexelTextureWithMipmapsIsComplete) {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makePlane({4.0f, 4.0f}));
  scene.materials.push_back(material("lit by ambient only", glm::vec3(0.0f), glm::vec3(1.0f),
                                     glm::vec3(0.0f), glm::vec3(0.0f)));
  scenes::Texture texel = solidTexture("one texel", glm::vec4(0.25f, 0.5f, 1.0f, 1.0f));
  texel.sampler.mipmaps = true;
  texel.levels = scenes::buildMipChain(texel.levels[0]);
  ASSERT_EQ(texel.levels.size(), 1u);
  scene.textures.push_back(texel);
  scene.objects.push_back(facingPlane("plane", 0, 0, 0.0, 0));
  scene.lights.globalAmbient = glm::vec3(1.0f);
  scene.cameras.push_back(frontCamera());
  const glm::vec4 c = pixel(render(scene, 16, 16), "color", 8, 8);
  EXPECT_FLOAT_EQ(c.r, 0.25f);
  EXPECT_FLOAT_EQ(c.g, 0.5f);
  EXPECT_FLOAT_EQ(c.b, 1.0f);
}

TEST_F(TextureTest, IncompleteMipChainIsRefusedNamingTheTexture) {
  std::vector<scenes::Image> chain = scenes::buildMipChain(gradient(8, 4));
  chain.pop_back();
  Texture2D texture(chain[0], "bricks");
  try {
    texture.enableMipmap(chain);
    FAIL() << "a chain without its 1x1 level was accepted";
  } catch (const GlError& e) {
    EXPECT_STREQ(e.what(), "texture 'bricks': mipmaps need 4 levels for 8x4, the scene built 3");
  }
}

TEST_F(TextureTest, TextureBeyondTheLimitIsRefusedBeforeUpload) {
  GLint limit = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
  scenes::Image wide;
  wide.width = limit + 1;
  wide.height = 1;
  wide.texels.assign(4u * static_cast<std::size_t>(wide.width), 0.5f);
  EXPECT_THROW(Texture2D(wide, "too wide"), GlLimitError);
}

TEST_F(TextureTest, MovedTextureKeepsItsObject) {
  Texture2D a(gradient(2, 2), "a");
  const GLuint id = a.id();
  Texture2D b(std::move(a));
  EXPECT_EQ(b.id(), id);
  EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the test
  EXPECT_EQ(glIsTexture(id), GL_TRUE);
}

}  // namespace
}  // namespace truelight::raster_gl::testing
