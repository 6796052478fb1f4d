#include "truelight/raster_gl/scene_renderer.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "truelight/data_dir/data_dir.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/raster_gl/cubemap.hpp"
#include "truelight/raster_gl/fault.hpp"
#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/raster_gl/gl_mesh.hpp"
#include "truelight/raster_gl/program_interface.hpp"
#include "truelight/raster_gl/shader_program.hpp"
#include "truelight/raster_gl/texture_2d.hpp"
#include "truelight/raster_gl/uniform_buffer.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/shading_material.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::raster_gl {

std::filesystem::path defaultShaderDir() {
  return data_dir::dataDir() / "raster_gl/shaders";
}

CameraPose CameraPose::from(const scenes::Camera& camera) {
  CameraPose pose;
  pose.position = glm::vec3(camera.position);
  pose.yawDegrees = static_cast<float>(camera.yawDegrees);
  pose.pitchDegrees = static_cast<float>(camera.pitchDegrees);
  pose.fovYDegrees = static_cast<float>(camera.fovYDegrees);
  pose.near = static_cast<float>(camera.near);
  pose.far = static_cast<float>(camera.far);
  return pose;
}

glm::mat4 CameraPose::view() const {
  // The course's camera, not lookAt.
  glm::mat4 view = glm::rotate(glm::mat4(1.0f), glm::radians(-pitchDegrees), glm::vec3(1, 0, 0));
  view = glm::rotate(view, glm::radians(-yawDegrees), glm::vec3(0, 1, 0));
  return glm::translate(view, -position);
}

namespace {

constexpr int kDiffuseUnit = 0;
constexpr int kSkyUnit = 1;

// An object's own matrix: its steps applied in order, the first acting first on the points.
glm::mat4 modelFromSteps(const std::vector<scenes::TransformStep>& steps) {
  glm::mat4 model(1.0f);
  for (const scenes::TransformStep& step : steps) {
    const glm::vec3 v(step.value);
    glm::mat4 m(1.0f);
    switch (step.kind) {
      case scenes::TransformStep::Kind::Scale:
        m = glm::scale(glm::mat4(1.0f), v);
        break;
      case scenes::TransformStep::Kind::Rotate:
        m = glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(step.degrees)), v);
        break;
      case scenes::TransformStep::Kind::Translate:
        m = glm::translate(glm::mat4(1.0f), v);
        break;
    }
    model = m * model;
  }
  return model;
}

// The uniforms of one program, by the TP2 names; -1 where the program has none.
struct Uniforms {
  GLint mvp = -1, view = -1, modelView = -1, normalMatrix = -1, nSpotLights = -1,
        globalAmbient = -1, objectId = -1, celLevels = -1;
};

struct ExpectedUniform {
  const char* name;
  GLenum type;
  GLint Uniforms::*slot;
};

const ExpectedUniform kPhongUniforms[] = {
    {"mvp", GL_FLOAT_MAT4, &Uniforms::mvp},
    {"view", GL_FLOAT_MAT4, &Uniforms::view},
    {"modelView", GL_FLOAT_MAT4, &Uniforms::modelView},
    {"normalMatrix", GL_FLOAT_MAT3, &Uniforms::normalMatrix},
    {"nSpotLights", GL_INT, &Uniforms::nSpotLights},
    {"globalAmbient", GL_FLOAT_VEC3, &Uniforms::globalAmbient},
    {"objectId", GL_INT, &Uniforms::objectId},
    {"celLevels", GL_INT, &Uniforms::celLevels},
};
const ExpectedUniform kEdgeUniforms[] = {
    {"mvp", GL_FLOAT_MAT4, &Uniforms::mvp},
    {"objectId", GL_INT, &Uniforms::objectId},
};
const ExpectedUniform kSkyUniforms[] = {
    {"mvp", GL_FLOAT_MAT4, &Uniforms::mvp},
};

// The program's active uniforms by name (array elements under their first element's name:
// "spotLights[0].ambient"), with their types and locations (-1 inside blocks), as the linked
// program reports them (glGetActiveUniform: OpenGL 3.1, where program interface queries are 4.3).
struct UniformSlot {
  GLenum type;
  GLint location;
};

std::map<std::string, UniformSlot> activeUniforms(GLuint program) {
  std::map<std::string, UniformSlot> uniforms;
  for (const ActiveUniform& u : activeUniformsOf(program)) {
    uniforms[u.name] = {u.type, glGetUniformLocation(program, u.name.c_str())};
  }
  return uniforms;
}

// Reads the uniforms' locations and checks their types; points every sampler at its unit
// (sampler2D: the diffuse unit, samplerCube: the sky's), whatever the shader set calls it.
template <std::size_t N>
Uniforms readUniforms(const ShaderProgram& program, const ExpectedUniform (&expected)[N]) {
  Uniforms uniforms;
  const GLuint id = program.id();
  const std::map<std::string, UniformSlot> active = activeUniforms(id);
  for (const ExpectedUniform& u : expected) {
    const auto found = active.find(u.name);
    // Absent, or unused (the driver dropped it): not set, silently, as the course's program
    // does (glGetUniformLocation gives -1, glUniform* on -1 does nothing). Whether a criterion
    // needs it is grade's question (program_interface.hpp).
    if (found == active.end()) continue;
    if (found->second.type != u.type) {
      throw BlockLayoutError("program '" + program.name() + "': uniform " + u.name + " is " +
                             glslTypeName(found->second.type) + ", expected " +
                             glslTypeName(u.type));
    }
    uniforms.*u.slot = found->second.location;
  }
  // Samplers by glUniform1i on the bound program (no layout(binding) in GLSL 3.30); the frame's
  // state cache forgets the program binding anyway.
  glUseProgram(id);
  for (const auto& [name, uniform] : active) {
    if (uniform.location < 0) continue;
    if (uniform.type == GL_SAMPLER_2D) glUniform1i(uniform.location, kDiffuseUnit);
    if (uniform.type == GL_SAMPLER_CUBE) glUniform1i(uniform.location, kSkyUnit);
  }
  glUseProgram(0);
  checkGlErrors("uniforms of program '" + program.name() + "'");
  return uniforms;
}

// The fragment output locations a program writes (location 0 always counts): the outputs its
// fragment source declares, each located by the linked program (OpenGL 3.3 lists no outputs).
std::array<bool, kAttachmentCount> writtenOutputs(const ShaderProgram& program) {
  std::array<bool, kAttachmentCount> written{};
  written[kColorTarget] = true;
  for (const FragmentOutput& output : program.fragmentOutputs()) {
    // An array's elements: "name" is its first; the others by subscript.
    const int elements = output.arraySize < 0 ? kAttachmentCount : std::max(output.arraySize, 1);
    for (int element = 0; element < elements; ++element) {
      const std::string name =
          element == 0 ? output.name : output.name + "[" + std::to_string(element) + "]";
      const GLint location = glGetFragDataLocation(program.id(), name.c_str());
      if (location >= 0 && location < kAttachmentCount) {
        written[static_cast<std::size_t>(location)] = true;
      }
    }
  }
  checkGlErrors("outputs of program '" + program.name() + "'");
  return written;
}

// The centre of a mesh's bounding box, in object space.
glm::vec3 meshCentre(const scenes::Mesh& mesh) {
  if (mesh.vertices.empty()) return glm::vec3(0.0f);
  glm::vec3 lo(mesh.vertices[0].position), hi(lo);
  for (const scenes::Vertex& v : mesh.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  return 0.5f * (lo + hi);
}

}  // namespace

struct SceneRenderer::Impl {
  const scenes::Scene* scene;
  RendererOptions options;
  std::vector<std::string> notes;

  ShaderProgram phong;
  std::optional<ShaderProgram> edge;
  std::optional<ShaderProgram> sky;
  Uniforms phongUniforms, edgeUniforms, skyUniforms;
  std::array<bool, kAttachmentCount> written{};
  std::optional<BlockLayout> materialLayout;
  std::optional<BlockLayout> lightingLayout;

  std::vector<Mesh> meshes;
  std::vector<glm::vec3> meshCentres;
  std::vector<Texture2D> textures;
  std::optional<Texture2D> white;  // for objects without a texture
  std::optional<Cubemap> skybox;
  std::optional<Mesh> skyCube;
  std::vector<UniformBuffer> materialBuffers;
  std::optional<UniformBuffer> lightingBuffer;

  Fault fault;
  // The material and texture each object is drawn with (its own but under stale-* faults).
  std::vector<std::pair<int, int>> looks;

  // Draw lists, ordered once: the scene does not change which objects are drawn.
  std::vector<int> opaque, outlined, glass;
  GlStateCache cache;

  explicit Impl(const scenes::Scene& s, RendererOptions o)
      : scene(&s), options(std::move(o)), phong(options.shaderDir, "phong") {}

  GLuint textureOf(int objectIndex) const {
    const int texture = looks[static_cast<std::size_t>(objectIndex)].second;
    return texture == scenes::kNoIndex || fault.kind == FaultKind::NoTexture
               ? white->id()
               : textures[static_cast<std::size_t>(texture)].id();
  }
  int materialOf(int objectIndex) const {
    return looks[static_cast<std::size_t>(objectIndex)].first;
  }
};

namespace {

// Under stale-material / stale-texture, each mesh object takes the previous mesh object's (in
// scene order, as the reference's hypotheses define it); the first keeps its own.
std::vector<std::pair<int, int>> objectLooks(const scenes::Scene& scene, FaultKind fault) {
  std::vector<std::pair<int, int>> looks;
  int previous = scenes::kNoIndex;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const scenes::Object& o = scene.objects[static_cast<std::size_t>(i)];
    looks.emplace_back(o.material, o.texture);
    if (o.mesh == scenes::kNoIndex || !o.visible) continue;
    if (previous != scenes::kNoIndex) {
      const scenes::Object& p = scene.objects[static_cast<std::size_t>(previous)];
      if (fault == FaultKind::StaleMaterial) looks.back().first = p.material;
      if (fault == FaultKind::StaleTexture) looks.back().second = p.texture;
    }
    previous = i;
  }
  return looks;
}

void setUpTextures(SceneRenderer::Impl& r) {
  // As the course's scene set-up does: the sampler settings are applied here, not by Texture2D.
  for (const scenes::Texture& t : r.scene->textures) {
    if (t.levels.empty()) throw GlError("texture '" + t.name + "' has no texels");
    Texture2D texture(t.levels[0], t.name);
    texture.setFiltering(t.sampler.filter);
    texture.setWrap(t.sampler.wrap);
    if (t.sampler.mipmaps) texture.enableMipmap(t.levels);
    texture.setLodBias(t.sampler.lodBias);
    r.textures.push_back(std::move(texture));
  }
  scenes::Image white;
  white.width = white.height = 1;
  white.texels = {1.0f, 1.0f, 1.0f, 1.0f};
  r.white.emplace(white, "white");
  if (r.scene->skybox != scenes::kNoIndex) {
    const scenes::Cubemap& cube = r.scene->cubemaps[static_cast<std::size_t>(r.scene->skybox)];
    r.skybox.emplace(cube, cube.name);
    r.skyCube.emplace(scenes::makeBox(glm::vec3(2.0f)), "sky cube");
  }
}

void sortDrawLists(SceneRenderer::Impl& r) {
  const auto& objects = r.scene->objects;
  for (int i = 0; i < static_cast<int>(objects.size()); ++i) {
    const scenes::Object& o = objects[static_cast<std::size_t>(i)];
    if (o.mesh == scenes::kNoIndex || !o.visible) continue;
    (o.glass ? r.glass : o.outlined ? r.outlined : r.opaque).push_back(i);
  }
  // One program draws them all: order by texture, then mesh, then material (E18).
  const auto key = [&r](int i) {
    const scenes::Object& o = r.scene->objects[static_cast<std::size_t>(i)];
    return std::make_tuple(r.textureOf(i), o.mesh, r.materialOf(i), i);
  };
  const auto byState = [&key](int a, int b) { return key(a) < key(b); };
  for (std::vector<int>* list : {&r.opaque, &r.outlined}) {
    std::sort(list->begin(), list->end(), byState);
    // Each texture's group starts with the mesh the previous group ended with, if it has it:
    // A1 A2 B1 B2 becomes A1 A2 B2 B1, one vertex array change fewer.
    int lastMesh = scenes::kNoIndex;
    for (auto group = list->begin(); group != list->end();) {
      const GLuint texture = r.textureOf(*group);
      const auto end =
          std::find_if(group, list->end(), [&](int i) { return r.textureOf(i) != texture; });
      std::stable_partition(group, end, [&](int i) {
        return r.scene->objects[static_cast<std::size_t>(i)].mesh == lastMesh;
      });
      lastMesh = r.scene->objects[static_cast<std::size_t>(*(end - 1))].mesh;
      group = end;
    }
  }
}

}  // namespace

SceneRenderer::SceneRenderer(const scenes::Scene& scene, RendererOptions options) {
  const Fault fault = parseFault(options.fault);
  impl_ = std::make_unique<Impl>(scene, std::move(options));
  Impl& r = *impl_;
  r.fault = fault;
  r.looks = objectLooks(scene, fault.kind);
  const bool anyOutlined = std::any_of(scene.objects.begin(), scene.objects.end(),
                                       [](const scenes::Object& o) { return o.outlined; });
  if (anyOutlined) r.edge.emplace(r.options.shaderDir, "edge");
  if (scene.skybox != scenes::kNoIndex) r.sky.emplace(r.options.shaderDir, "sky");

  r.phongUniforms = readUniforms(r.phong, kPhongUniforms);
  if (r.edge) r.edgeUniforms = readUniforms(*r.edge, kEdgeUniforms);
  if (r.sky) r.skyUniforms = readUniforms(*r.sky, kSkyUniforms);
  r.written = writtenOutputs(r.phong);
  r.materialLayout.emplace(r.phong.id(), "phong", "MaterialBlock", shading::kMaterialBlockBinding);
  r.lightingLayout.emplace(r.phong.id(), "phong", "LightingBlock", shading::kLightingBlockBinding);
  for (const BlockLayout* layout : {&*r.materialLayout, &*r.lightingLayout}) {
    r.notes.insert(r.notes.end(), layout->notes().begin(), layout->notes().end());
  }
  if (r.lightingLayout->present() &&
      static_cast<int>(scene.lights.spots.size()) > r.lightingLayout->spotSlots()) {
    throw SpotSlotsError(r.lightingLayout->spotSlots(),
                         static_cast<int>(scene.lights.spots.size()));
  }

  for (const scenes::Mesh& mesh : scene.meshes) {
    r.meshes.emplace_back(mesh, mesh.name);
    r.meshCentres.push_back(meshCentre(mesh));
  }
  setUpTextures(r);
  // One buffer per material, filled once: a draw only rebinds (E17 without re-uploading).
  for (const scenes::Material& m : scene.materials) {
    const std::vector<std::byte> bytes = r.materialLayout->pack(scenes::toShadingMaterial(m));
    UniformBuffer buffer(std::max<std::size_t>(bytes.size(), 16), "material " + m.name);
    if (!bytes.empty()) buffer.updateData(bytes.data(), 0, bytes.size());
    r.materialBuffers.push_back(std::move(buffer));
  }
  r.lightingBuffer.emplace(std::max<std::size_t>(r.lightingLayout->dataSize(), 16), "lighting");
  sortDrawLists(r);
  checkGlErrors("scene set-up");
}

SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

void SceneRenderer::setCel(bool cel) {
  impl_->options.cel = cel;
}
void SceneRenderer::setOutlines(bool outlines) {
  impl_->options.outlines = outlines;
}
const RendererOptions& SceneRenderer::options() const {
  return impl_->options;
}
const std::vector<std::string>& SceneRenderer::notes() const {
  return impl_->notes;
}

namespace {

struct FrameContext {
  glm::mat4 view;
  glm::mat4 projection;
  std::vector<glm::mat4> worlds;  // per object
  FrameStats stats;
};

std::vector<glm::mat4> worldMatrices(const scenes::Scene& scene) {
  std::vector<glm::mat4> worlds(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scenes::Object& o = scene.objects[i];
    const glm::mat4 local = modelFromSteps(o.transform);
    worlds[i] =
        o.parent == scenes::kNoIndex ? local : worlds[static_cast<std::size_t>(o.parent)] * local;
  }
  return worlds;
}

// The lights of this frame in world space: the spots follow their parents (E16).
shading::LightingBlock frameLights(const scenes::Scene& scene, const std::vector<glm::mat4>& worlds,
                                   bool followParents) {
  shading::LightingBlock block{};
  if (scene.lights.sun) {
    block.dirLight.ambient = scene.lights.sun->ambient;
    block.dirLight.diffuse = scene.lights.sun->diffuse;
    block.dirLight.specular = scene.lights.sun->specular;
    block.dirLight.direction = scene.lights.sun->direction;
  } else {
    block.dirLight.direction = glm::vec3(0.0f, -1.0f, 0.0f);  // colours 0: no light
  }
  for (std::size_t k = 0; k < scene.lights.spots.size() && k < 16; ++k) {
    const scenes::SpotLight& s = scene.lights.spots[k];
    const glm::mat4 parent = s.parent == scenes::kNoIndex || !followParents
                                 ? glm::mat4(1.0f)
                                 : worlds[static_cast<std::size_t>(s.parent)];
    shading::SpotLight& out = block.spotLights[k];
    out.ambient = s.ambient;
    out.diffuse = s.diffuse;
    out.specular = s.specular;
    out.position = glm::vec3(parent * glm::vec4(s.position, 1.0f));
    // A direction moves by the linear part (not the normal matrix); a degenerate parent (scale
    // 0) leaves it unnormalized rather than NaN: the shared code then gives no light.
    const glm::vec3 direction = glm::mat3(parent) * s.direction;
    const float length = glm::length(direction);
    out.direction = length > 1e-20f ? direction / length : direction;
    out.exponent = s.exponent;
    out.openingAngle = s.openingAngleDegrees;
  }
  return block;
}

void drawObject(SceneRenderer::Impl& r, FrameContext& f, const Uniforms& u, int index,
                bool bindSurface) {
  const scenes::Object& o = r.scene->objects[static_cast<std::size_t>(index)];
  if (bindSurface) {
    r.cache.bindTexture(kDiffuseUnit, GL_TEXTURE_2D, r.textureOf(index));
    r.cache.bindUniformBuffer(
        shading::kMaterialBlockBinding,
        r.materialBuffers[static_cast<std::size_t>(r.materialOf(index))].id());
  }
  const Mesh& mesh = r.meshes[static_cast<std::size_t>(o.mesh)];
  r.cache.bindVertexArray(mesh.vertexArray());
  const glm::mat4 modelView = f.view * f.worlds[static_cast<std::size_t>(index)];
  const glm::mat4 mvp = f.projection * modelView;
  const glm::mat3 normalMatrix = r.fault.kind == FaultKind::NoNormalMatrix
                                     ? glm::mat3(modelView)
                                     : glm::transpose(glm::inverse(glm::mat3(modelView)));
  if (u.mvp >= 0) glUniformMatrix4fv(u.mvp, 1, GL_FALSE, glm::value_ptr(mvp));
  if (u.modelView >= 0) glUniformMatrix4fv(u.modelView, 1, GL_FALSE, glm::value_ptr(modelView));
  if (u.normalMatrix >= 0) {
    glUniformMatrix3fv(u.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
  }
  if (u.objectId >= 0) glUniform1i(u.objectId, index);
  mesh.draw();
  ++f.stats.drawCalls;
}

void usePhong(SceneRenderer::Impl& r, FrameContext& f, int spotCount) {
  r.cache.useProgram(r.phong.id());
  const Uniforms& u = r.phongUniforms;
  // Per-frame uniforms; glUseProgram keeps them, but a frame sets them once anyway (cheap).
  if (u.view >= 0) glUniformMatrix4fv(u.view, 1, GL_FALSE, glm::value_ptr(f.view));
  if (u.nSpotLights >= 0) glUniform1i(u.nSpotLights, spotCount);
  if (u.globalAmbient >= 0) {
    glUniform3fv(u.globalAmbient, 1, glm::value_ptr(r.scene->lights.globalAmbient));
  }
  if (u.celLevels >= 0) {
    int levels = r.options.cel ? shading::kDefaultCelLevels : 0;
    if (r.fault.kind == FaultKind::NoCel) levels = 0;
    if (r.fault.kind == FaultKind::CelLevels) levels = r.fault.celLevels;
    glUniform1i(u.celLevels, levels);
  }
}

void drawOutlined(SceneRenderer::Impl& r, FrameContext& f, int spotCount) {
  if (r.outlined.empty()) return;
  const bool outlines = r.options.outlines && r.edge;
  const bool stencil = outlines && r.fault.kind != FaultKind::NoOutlineStencil;
  usePhong(r, f, spotCount);
  if (stencil) {
    // Stencil 1 wherever an outlined object passes the depth test (E6, E7).
    r.cache.set(GL_STENCIL_TEST, true);
    glStencilMask(0xFF);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  }
  for (int i : r.outlined) drawObject(r, f, r.phongUniforms, i, true);
  if (!outlines) return;
  // The pushed-out copies, where the stencil is not 1, writing no stencil.
  if (stencil) {
    glStencilMask(0x00);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
  }
  r.cache.useProgram(r.edge->id());
  for (int i : r.outlined) drawObject(r, f, r.edgeUniforms, i, false);
  if (stencil) {
    // Restored: writes back on (glClear honours the stencil mask), test off (E9).
    glStencilMask(0xFF);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    r.cache.set(GL_STENCIL_TEST, false);
  }
}

void drawSky(SceneRenderer::Impl& r, FrameContext& f) {
  if (!r.sky) return;
  r.cache.useProgram(r.sky->id());
  r.cache.bindTexture(kSkyUnit, GL_TEXTURE_CUBE_MAP, r.skybox->id());
  r.cache.bindVertexArray(r.skyCube->vertexArray());
  const glm::mat4 mvp = f.projection * glm::mat4(glm::mat3(f.view));  // no translation
  if (r.skyUniforms.mvp >= 0)
    glUniformMatrix4fv(r.skyUniforms.mvp, 1, GL_FALSE, glm::value_ptr(mvp));
  glDepthFunc(GL_LEQUAL);
  r.skyCube->draw();
  ++f.stats.drawCalls;
  glDepthFunc(GL_LESS);
}

void drawGlass(SceneRenderer::Impl& r, FrameContext& f, int spotCount) {
  if (r.glass.empty()) return;
  std::vector<std::pair<float, int>> order;
  for (int i : r.glass) {
    const scenes::Object& o = r.scene->objects[static_cast<std::size_t>(i)];
    const glm::vec3 centre = r.meshCentres[static_cast<std::size_t>(o.mesh)];
    const glm::vec4 centreView =
        f.view * f.worlds[static_cast<std::size_t>(i)] * glm::vec4(centre, 1);
    order.emplace_back(glm::length(glm::vec3(centreView)), i);
  }
  if (r.fault.kind != FaultKind::GlassUnsorted) {
    // Farthest first; ties keep scene order.
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
  }
  usePhong(r, f, spotCount);
  // Blending on the colour target only: the auxiliary targets take the nearest glass as is.
  r.cache.setIndexed(GL_BLEND, kColorTarget, true);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (const auto& [distance, i] : order) drawObject(r, f, r.phongUniforms, i, true);
  r.cache.setIndexed(GL_BLEND, kColorTarget, false);
}

}  // namespace

FrameStats SceneRenderer::draw(const Framebuffer& target, const CameraPose& camera) {
  Impl& r = *impl_;
  r.cache.forget();
  r.cache.resetCounters();
  FrameContext f;
  f.view = camera.view();
  f.projection = glm::perspective(glm::radians(camera.fovYDegrees),
                                  static_cast<float>(target.width()) / target.height(), camera.near,
                                  camera.far);
  f.worlds = worldMatrices(*r.scene);

  const int spotCount = static_cast<int>(std::min<std::size_t>(r.scene->lights.spots.size(), 16));
  shading::LightingBlock lights =
      frameLights(*r.scene, f.worlds, r.fault.kind != FaultKind::LightsIgnoreParent);
  SpotAngleUnits units = r.options.spotAngleUnits;
  for (int k = 0; k < spotCount; ++k) {
    shading::SpotLight& spot = lights.spotLights[k];
    // The shader computes mat3(view) * direction: hand it the direction that gives the world one.
    if (r.fault.kind == FaultKind::SpotDirectionWorld) {
      spot.direction = glm::inverse(glm::mat3(f.view)) * spot.direction;
    }
    if (r.fault.kind == FaultKind::NoSpotCutoff) spot.openingAngle = 90.0f;
  }
  if (r.fault.kind == FaultKind::OpeningAngleRadians) {
    units = units == SpotAngleUnits::Degrees ? SpotAngleUnits::Radians : SpotAngleUnits::Degrees;
  }
  const std::vector<std::byte> lightBytes = r.lightingLayout->pack(lights, spotCount, units);
  if (!lightBytes.empty()) r.lightingBuffer->updateData(lightBytes.data(), 0, lightBytes.size());

  // The frame's only clear (E8), into every target: glClear reaches only the draw buffers, and a
  // target the shaders do not write must still read back as its clear value (softpipe's
  // renderbuffers start with garbage). The masks must allow it to reach every buffer.
  std::array<bool, kAttachmentCount> everyTarget{};
  everyTarget.fill(true);
  target.bindForDrawing(everyTarget);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glStencilMask(0xFF);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  ++f.stats.clears;
  if (r.written != everyTarget) target.bindForDrawing(r.written);
  r.cache.set(GL_DEPTH_TEST, true);
  glDepthFunc(GL_LESS);
  r.cache.set(GL_STENCIL_TEST, false);
  r.cache.setIndexed(GL_BLEND, kColorTarget, false);
  r.cache.set(GL_CULL_FACE, false);

  r.cache.bindUniformBuffer(shading::kLightingBlockBinding, r.lightingBuffer->id());
  if (!r.opaque.empty()) {
    usePhong(r, f, spotCount);
    for (int i : r.opaque) drawObject(r, f, r.phongUniforms, i, true);
  }
  drawOutlined(r, f, spotCount);
  drawSky(r, f);
  drawGlass(r, f, spotCount);
  target.resolve();
  checkGlErrors("frame");
  f.stats.counters = r.cache.counters();
  return f.stats;
}

images::LayeredImage readRenderLayers(const Framebuffer& target) {
  images::LayeredImage image = images::layers::makeRenderImage(target.width(), target.height());
  const auto copy = [&image, &target](Attachment attachment, const std::string& layer,
                                      std::initializer_list<const char*> channels) {
    const int n = static_cast<int>(channels.size());
    const std::vector<float> pixels = target.read(attachment, n);
    int c = 0;
    for (const char* channel : channels) {
      images::Plane& plane = image.channel(layer + "." + channel);
      for (std::size_t p = 0; p < plane.size(); ++p) plane[p] = pixels[p * n + c];
      ++c;
    }
  };
  copy(kColorTarget, images::layers::kColor, {"R", "G", "B", "A"});
  copy(kPositionTarget, images::layers::kPosition, {"X", "Y", "Z"});
  copy(kNormalTarget, images::layers::kNormal, {"X", "Y", "Z"});
  copy(kUvTarget, images::layers::kUv, {"U", "V"});
  copy(kLightingTarget, images::layers::kLighting, {"R", "G", "B"});
  // The target holds index + 1, so that the clear value 0 reads as -1 (nothing).
  const std::vector<float> ids = target.read(kObjectTarget, 1);
  images::Plane& plane = image.channel(std::string(images::layers::kObject) + ".id");
  for (std::size_t p = 0; p < plane.size(); ++p) plane[p] = std::round(ids[p]) - 1.0f;
  return image;
}

}  // namespace truelight::raster_gl
