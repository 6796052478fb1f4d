// The shader interface: our phong program's blocks match the C++ std140 structs; foreign TP2
// shader sets are filled at the offsets their own linked program reports; what cannot work is
// refused with a message naming the member or the file and line.
#include <algorithm>
#include <cstddef>

#include "gl_test_support.hpp"
#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/program_interface.hpp"
#include "truelight/raster_gl/shader_program.hpp"
#include "truelight/shading/uniforms.hpp"

namespace truelight::raster_gl::testing {
namespace {

class InterfaceTest : public GlTest {};

// The smallest vertex shader a foreign set may have: a position, transformed.
constexpr const char* kPositionOnlyVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); }
)";

GLint memberOffset(GLuint program, const std::string& name) {
  const char* names[] = {name.c_str()};
  GLuint index = GL_INVALID_INDEX;
  glGetUniformIndices(program, 1, names, &index);
  EXPECT_NE(index, GL_INVALID_INDEX) << name;
  GLint offset = -1;
  if (index != GL_INVALID_INDEX)
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_OFFSET, &offset);
  return offset;
}

GLint blockSize(GLuint program, const char* block) {
  GLint size = 0;
  glGetActiveUniformBlockiv(program, glGetUniformBlockIndex(program, block),
                            GL_UNIFORM_BLOCK_DATA_SIZE, &size);
  return size;
}

TEST_F(InterfaceTest, PhongBlockOffsetsEqualTheCppStructs) {
  const ShaderProgram phong(defaultShaderDir(), "phong");
  using shading::LightingBlock;
  using shading::Material;
  using shading::SpotLight;
  EXPECT_EQ(blockSize(phong.id(), "MaterialBlock"),
            static_cast<GLint>(sizeof(shading::MaterialBlock)));
  EXPECT_EQ(blockSize(phong.id(), "LightingBlock"), static_cast<GLint>(sizeof(LightingBlock)));
  EXPECT_EQ(memberOffset(phong.id(), "mat.emission"),
            static_cast<GLint>(offsetof(Material, emission)));
  EXPECT_EQ(memberOffset(phong.id(), "mat.ambient"),
            static_cast<GLint>(offsetof(Material, ambient)));
  EXPECT_EQ(memberOffset(phong.id(), "mat.diffuse"),
            static_cast<GLint>(offsetof(Material, diffuse)));
  EXPECT_EQ(memberOffset(phong.id(), "mat.specular"),
            static_cast<GLint>(offsetof(Material, specular)));
  EXPECT_EQ(memberOffset(phong.id(), "mat.shininess"),
            static_cast<GLint>(offsetof(Material, shininess)));
  EXPECT_EQ(memberOffset(phong.id(), "dirLight.direction"),
            static_cast<GLint>(offsetof(shading::DirectionalLight, direction)));
  const auto spots = static_cast<GLint>(offsetof(LightingBlock, spotLights));
  for (int k : {0, 1, 15}) {
    const std::string spot = "spotLights[" + std::to_string(k) + "].";
    const GLint base = spots + k * static_cast<GLint>(sizeof(SpotLight));
    EXPECT_EQ(memberOffset(phong.id(), spot + "ambient"),
              base + static_cast<GLint>(offsetof(SpotLight, ambient)));
    EXPECT_EQ(memberOffset(phong.id(), spot + "position"),
              base + static_cast<GLint>(offsetof(SpotLight, position)));
    EXPECT_EQ(memberOffset(phong.id(), spot + "direction"),
              base + static_cast<GLint>(offsetof(SpotLight, direction)));
    EXPECT_EQ(memberOffset(phong.id(), spot + "exponent"),
              base + static_cast<GLint>(offsetof(SpotLight, exponent)));
    EXPECT_EQ(memberOffset(phong.id(), spot + "openingAngle"),
              base + static_cast<GLint>(offsetof(SpotLight, openingAngle)));
  }
}

// A student's TP2 set, written without truelight's includes: SLOTS spot slots, the exponent of
// type EXPONENT_TYPE; the fragment shows spotLights[2].diffuse and spotLights[1].openingAngle so
// that the test can see what landed where.
std::filesystem::path foreignSet(const std::string& name, int slots,
                                 const std::string& exponentType) {
  const std::string vs = kPositionOnlyVertexShader;
  const std::string fs =
      "#version 330 core\n"
      "struct Material { vec3 emission; vec3 ambient; vec3 diffuse; vec3 specular; "
      "float shininess; };\n"
      "struct DirectionalLight { vec3 ambient; vec3 diffuse; vec3 specular; vec3 direction; };\n"
      "struct SpotLight { vec3 ambient; vec3 diffuse; vec3 specular; vec3 position;\n"
      "  vec3 direction; " +
      exponentType +
      " exponent; float openingAngle; };\n"
      "layout(std140) uniform MaterialBlock { Material mat; };\n"
      "layout(std140) uniform LightingBlock {\n"
      "  DirectionalLight dirLight; SpotLight spotLights[" +
      std::to_string(slots) +
      "]; };\n"
      "uniform int nSpotLights;\n"
      "out vec4 FragColor;\n"
      "void main() {\n"
      "  FragColor = vec4(spotLights[" +
      std::to_string(std::min(slots - 1, 2)) +
      "].diffuse + mat.emission, spotLights[1].openingAngle);\n"
      "}\n";
  return writeShaderSet(name, {{"phong.vs.glsl", vs}, {"phong.fs.glsl", fs}});
}

scenes::Scene threeSpotScene() {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makePlane({4.0f, 4.0f}));
  scene.materials.push_back(material("m", glm::vec3(0.0f, 0.0f, 0.25f), glm::vec3(1.0f),
                                     glm::vec3(1.0f), glm::vec3(0.0f)));
  scene.objects.push_back(facingPlane("plane", 0, 0, 0.0));
  for (int k = 0; k < 3; ++k) {
    scenes::SpotLight spot;
    spot.name = "s" + std::to_string(k);
    spot.diffuse = glm::vec3(0.25f * k, 0.5f, 0.0f);
    spot.openingAngleDegrees = 30.0f + 10.0f * k;
    scene.lights.spots.push_back(spot);
  }
  scene.cameras.push_back(frontCamera());
  return scene;
}

TEST_F(InterfaceTest, NineSlotSpotArrayWorks) {
  RendererOptions options;
  options.shaderDir = foreignSet("nine", 9, "float");
  options.spotAngleUnits = SpotAngleUnits::Radians;
  const scenes::Scene scene = threeSpotScene();
  SceneRenderer renderer(scene, options);
  // The foreign set reads no modelView, normalMatrix... : skipped silently, as the course's
  // program does (glUniform* on location -1).
  for (const std::string& note : renderer.notes())
    EXPECT_EQ(note.find("uniform"), std::string::npos) << note;
  Framebuffer target(16, 16, false, "nine");
  renderer.draw(target, CameraPose::from(scene.cameras[0]));
  image_.emplace(readRenderLayers(target));
  const glm::vec4 c = pixel(*image_, "color", 8, 8);
  EXPECT_FLOAT_EQ(c.r, 0.5f);
  EXPECT_FLOAT_EQ(c.g, 0.5f);
  EXPECT_FLOAT_EQ(c.b, 0.25f);
  EXPECT_FLOAT_EQ(c.a, glm::radians(40.0f)) << "--spot-angle-units rad converts";
  // A foreign set writes no auxiliary outputs: they keep their clear value.
  EXPECT_EQ(objectId(*image_, 8, 8), -1.0f);
}

// OpenGL 3.3 cannot list a program's outputs: they are named from the fragment source and located
// by the linked program, whatever they are called.
TEST_F(InterfaceTest, OutputsAreLocatedByTheirNames) {
  const std::string vs = kPositionOnlyVertexShader;
  const std::string fs = R"(#version 330 core
uniform int objectId;
out vec4 colour;  // the only output without a location: the linker puts it at 0
layout(location = 4) out vec4 whichObject;
void helper(out vec4 notAnOutput) { notAnOutput = vec4(0.0); }
void main() {
  vec4 unused;
  helper(unused);
  colour = vec4(0.25, 0.5, 0.75, 1.0);
  whichObject = vec4(float(objectId + 1), 0.0, 0.0, 0.0);
}
)";
  RendererOptions options;
  options.shaderDir =
      writeShaderSet("named_outputs", {{"phong.vs.glsl", vs}, {"phong.fs.glsl", fs}});
  const scenes::Scene scene = threeSpotScene();
  const images::LayeredImage& image = render(scene, 16, 16, options);
  EXPECT_FLOAT_EQ(pixel(image, "color", 8, 8).b, 0.75f);
  EXPECT_EQ(objectId(image, 8, 8), 0.0f) << "location 4 was written but not drawn into";
  // Location 1 is not written: its draw buffer is off and it keeps the clear value.
  EXPECT_EQ(pixel(image, "position", 8, 8, 3), glm::vec4(0.0f));
}

TEST_F(InterfaceTest, TooFewSlotsFailsNamingTheMember) {
  RendererOptions options;
  options.shaderDir = foreignSet("two", 2, "float");
  try {
    SceneRenderer renderer(threeSpotScene(), options);
    FAIL() << "a 2-slot block accepted 3 spots";
  } catch (const SpotSlotsError& e) {
    EXPECT_NE(std::string(e.what()).find("spotLights has 2 slots, the scene has 3"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.slots(), 2);
    EXPECT_EQ(e.needed(), 3);
  }
}

// A 12-slot array (a student's MAX_SPOTS) with the scene's 3 spots: the slots past them are
// zero, whatever the shader reads there (a loop over the whole array sees no light from them).
TEST_F(InterfaceTest, SlotsPastTheScenesSpotsAreOff) {
  const std::string vs = kPositionOnlyVertexShader;
  const std::string fs = R"(#version 330 core
struct SpotLight { vec3 ambient; vec3 diffuse; vec3 specular; vec3 position; vec3 direction;
  float exponent; float openingAngle; };
struct DirectionalLight { vec3 ambient; vec3 diffuse; vec3 specular; vec3 direction; };
layout(std140) uniform LightingBlock { DirectionalLight dirLight; SpotLight spotLights[12]; }
  lights;
out vec4 FragColor;
void main() {
  vec4 past = vec4(0.0);
  for (int i = 3; i < lights.spotLights.length(); i++) {
    past += vec4(lights.spotLights[i].ambient + lights.spotLights[i].diffuse +
                 lights.spotLights[i].specular + lights.spotLights[i].position +
                 lights.spotLights[i].direction,
                 lights.spotLights[i].exponent + lights.spotLights[i].openingAngle);
  }
  FragColor = vec4(abs(past.rgb), 0.0) + vec4(0.0, 0.0, 0.0, abs(past.a)) +
              vec4(0.0, lights.spotLights[2].diffuse.y, 0.0, 0.0);
}
)";
  RendererOptions options;
  options.shaderDir = writeShaderSet("twelve", {{"phong.vs.glsl", vs}, {"phong.fs.glsl", fs}});
  const scenes::Scene scene = threeSpotScene();
  SceneRenderer renderer(scene, options);
  Framebuffer target(16, 16, false, "twelve");
  renderer.draw(target, CameraPose::from(scene.cameras[0]));
  image_.emplace(readRenderLayers(target));
  const glm::vec4 c = pixel(*image_, "color", 8, 8);
  EXPECT_FLOAT_EQ(c.g, 0.5f) << "the third spot is there";
  EXPECT_EQ(glm::vec3(c.r, 0.0f, c.b), glm::vec3(0.0f)) << "slots 3 to 11 hold colours";
  EXPECT_EQ(c.a, 0.0f) << "slots 3 to 11 hold an exponent or an opening angle";
}

// What a program reads, as the driver says: the uniforms and blocks its shaders use, not those
// they only declare; blocks by block name, whatever their instance names.
TEST_F(InterfaceTest, InterfaceListsWhatTheShadersRead) {
  const auto dir = writeShaderSet(
      "reads", {{"phong.vs.glsl",
                 "#version 330 core\nlayout(location = 0) in vec3 p;\nuniform mat4 mvp;\n"
                 "uniform mat3 normalMatrix;\nvoid main() { gl_Position = mvp * "
                 "vec4(p, 1.0); }\n"},
                {"phong.fs.glsl",
                 "#version 330 core\nuniform sampler2D tex;\nuniform samplerCube unused;\n"
                 "uniform ivec2 odd;\n"
                 "layout(std140) uniform MaterialBlock { vec3 emission; } material;\n"
                 "layout(std140) uniform LightingBlock { vec3 ambient; };\nout vec4 c;\n"
                 "void main() { c = texture(tex, vec2(odd)) + vec4(material.emission, 1.0); }\n"}});
  ShaderProgram program(dir, "phong");
  const ProgramInterface interface = readProgramInterface(program.id());
  std::vector<std::string> uniforms;
  for (const ProgramInterface::Uniform& u : interface.uniforms)
    uniforms.push_back(u.name + " " + u.type);
  std::sort(uniforms.begin(), uniforms.end());  // the driver's order is its own
  ASSERT_EQ(uniforms.size(), 3u);
  EXPECT_EQ(uniforms[0], "mvp mat4");
  EXPECT_EQ(uniforms[1].rfind("odd GL_type_", 0), 0u) << uniforms[1] << ": one word";
  EXPECT_EQ(uniforms[2], "tex sampler2D");
  EXPECT_EQ(interface.blocks, std::vector<std::string>{"MaterialBlock"});
  EXPECT_NE(interfaceText(interface).find("block MaterialBlock\n"), std::string::npos);
}

TEST_F(InterfaceTest, WronglyTypedMemberFailsNamingTheMember) {
  RendererOptions options;
  options.shaderDir = foreignSet("int_exponent", 9, "int");
  try {
    SceneRenderer renderer(threeSpotScene(), options);
    FAIL() << "an int exponent was accepted";
  } catch (const BlockLayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("member spotLights[0].exponent is int, expected float"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(InterfaceTest, MissingShaderFileIsNamed) {
  const auto dir =
      writeShaderSet("missing", {{"phong.vs.glsl", "#version 330 core\nvoid main() {}\n"}});
  try {
    ShaderProgram program(dir, "phong");
    FAIL();
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("phong.fs.glsl: no such shader file"), std::string::npos)
        << e.what();
  }
}

TEST_F(InterfaceTest, CompileErrorIsReportedAtFileAndLine) {
  const auto dir = writeShaderSet(
      "broken", {{"phong.vs.glsl", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n"},
                 {"phong.fs.glsl",
                  "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(1.0) +;\n}\n"}});
  try {
    expectDriverErrors_ = true;
    ShaderProgram program(dir, "phong");
    FAIL();
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("phong.fs.glsl:4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace truelight::raster_gl::testing
