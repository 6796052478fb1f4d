#include "truelight/raster_gl/block_layout.hpp"

#include <algorithm>
#include <cstring>

#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

namespace {

// "LightingBlock.spotLights[2].ambient" (a block with an instance name) -> "spotLights[2].ambient"
std::string withoutBlockPrefix(const std::string& name, const std::string& blockName) {
  const std::string prefix = blockName + ".";
  return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
}

// The spot slot of "spotLights[K].field", or -1.
int spotSlot(const std::string& name) {
  const std::string prefix = "spotLights[";
  if (name.rfind(prefix, 0) != 0) return -1;
  return std::atoi(name.c_str() + prefix.size());
}

}  // namespace

SpotSlotsError::SpotSlotsError(int slots, int needed)
    : BlockLayoutError("program 'phong', block LightingBlock: member spotLights has " +
                       std::to_string(slots) + " slots, the scene has " + std::to_string(needed) +
                       " spots"),
      slots_(slots),
      needed_(needed) {}

std::string glslTypeName(GLenum type) {
  switch (type) {
    case GL_FLOAT:
      return "float";
    case GL_FLOAT_VEC2:
      return "vec2";
    case GL_FLOAT_VEC3:
      return "vec3";
    case GL_FLOAT_VEC4:
      return "vec4";
    case GL_INT:
      return "int";
    case GL_INT_VEC3:
      return "ivec3";
    case GL_UNSIGNED_INT:
      return "uint";
    case GL_BOOL:
      return "bool";
    case GL_FLOAT_MAT3:
      return "mat3";
    case GL_FLOAT_MAT4:
      return "mat4";
    case GL_SAMPLER_2D:
      return "sampler2D";
    case GL_SAMPLER_CUBE:
      return "samplerCube";
    default:
      return "GL type 0x" + std::to_string(type);
  }
}

BlockLayout::BlockLayout(GLuint program, const std::string& programName,
                         const std::string& blockName, GLuint binding)
    : where_("program '" + programName + "', block " + blockName) {
  const GLuint block = glGetUniformBlockIndex(program, blockName.c_str());
  if (block == GL_INVALID_INDEX) {
    notes_.push_back(where_ + ": not active (the shaders do not use it); nothing uploaded");
    return;
  }
  present_ = true;
  glUniformBlockBinding(program, block, binding);
  GLint size = 0;
  glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
  dataSize_ = static_cast<std::size_t>(size);
  GLint count = 0;
  glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &count);
  std::vector<GLint> indices(static_cast<std::size_t>(count));
  glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES,
                            indices.data());
  std::vector<GLuint> uindices(indices.begin(), indices.end());
  std::vector<GLint> offsets(uindices.size()), types(uindices.size()), sizes(uindices.size());
  glGetActiveUniformsiv(program, count, uindices.data(), GL_UNIFORM_OFFSET, offsets.data());
  glGetActiveUniformsiv(program, count, uindices.data(), GL_UNIFORM_TYPE, types.data());
  for (std::size_t i = 0; i < uindices.size(); ++i) {
    char name[256] = {};
    glGetActiveUniformName(program, uindices[i], sizeof name, nullptr, name);
    Member m{withoutBlockPrefix(name, blockName), static_cast<GLenum>(types[i]), offsets[i]};
    spotSlots_ = std::max(spotSlots_, spotSlot(m.name) + 1);
    members_.push_back(std::move(m));
  }
  checkGlErrors(where_);
  // Every member the course defines must be there, with its type.
  if (blockName == "MaterialBlock") {
    for (const char* field : {"mat.emission", "mat.ambient", "mat.diffuse", "mat.specular"}) {
      member(field, GL_FLOAT_VEC3);
    }
    member("mat.shininess", GL_FLOAT);
  } else {
    for (const char* field : {"ambient", "diffuse", "specular", "direction"}) {
      member(std::string("dirLight.") + field, GL_FLOAT_VEC3);
    }
    for (int k = 0; k < spotSlots_; ++k) {
      const std::string spot = "spotLights[" + std::to_string(k) + "].";
      for (const char* field : {"ambient", "diffuse", "specular", "position", "direction"}) {
        member(spot + field, GL_FLOAT_VEC3);
      }
      member(spot + "exponent", GL_FLOAT);
      member(spot + "openingAngle", GL_FLOAT);
    }
  }
}

const BlockLayout::Member& BlockLayout::member(const std::string& name, GLenum type) const {
  const auto found = std::find_if(members_.begin(), members_.end(),
                                  [&](const Member& m) { return m.name == name; });
  if (found == members_.end()) {
    throw BlockLayoutError(where_ + ": no member " + name + " (expected " + glslTypeName(type) +
                           ", as in the course's uniform structs)");
  }
  if (found->type != type) {
    throw BlockLayoutError(where_ + ": member " + name + " is " + glslTypeName(found->type) +
                           ", expected " + glslTypeName(type));
  }
  return *found;
}

void BlockLayout::write(std::vector<std::byte>& bytes, const std::string& name, const float* values,
                        int count) const {
  const Member& m = member(name, count == 3 ? GL_FLOAT_VEC3 : GL_FLOAT);
  const std::size_t end = static_cast<std::size_t>(m.offset) + sizeof(float) * count;
  if (m.offset < 0 || end > bytes.size()) {
    throw BlockLayoutError(where_ + ": member " + name + " lies outside the block");
  }
  std::memcpy(bytes.data() + m.offset, values, sizeof(float) * static_cast<std::size_t>(count));
}

std::vector<std::byte> BlockLayout::pack(const shading::Material& material) const {
  std::vector<std::byte> bytes(dataSize_);
  if (!present_) return bytes;
  write(bytes, "mat.emission", &material.emission.x, 3);
  write(bytes, "mat.ambient", &material.ambient.x, 3);
  write(bytes, "mat.diffuse", &material.diffuse.x, 3);
  write(bytes, "mat.specular", &material.specular.x, 3);
  write(bytes, "mat.shininess", &material.shininess, 1);
  return bytes;
}

std::vector<std::byte> BlockLayout::pack(const shading::LightingBlock& lights, int spotCount,
                                         SpotAngleUnits units) const {
  std::vector<std::byte> bytes(dataSize_);
  if (!present_) return bytes;
  if (spotCount > spotSlots_) throw SpotSlotsError(spotSlots_, spotCount);
  write(bytes, "dirLight.ambient", &lights.dirLight.ambient.x, 3);
  write(bytes, "dirLight.diffuse", &lights.dirLight.diffuse.x, 3);
  write(bytes, "dirLight.specular", &lights.dirLight.specular.x, 3);
  write(bytes, "dirLight.direction", &lights.dirLight.direction.x, 3);
  for (int k = 0; k < spotCount; ++k) {
    const shading::SpotLight& spot = lights.spotLights[k];
    const std::string name = "spotLights[" + std::to_string(k) + "].";
    write(bytes, name + "ambient", &spot.ambient.x, 3);
    write(bytes, name + "diffuse", &spot.diffuse.x, 3);
    write(bytes, name + "specular", &spot.specular.x, 3);
    write(bytes, name + "position", &spot.position.x, 3);
    write(bytes, name + "direction", &spot.direction.x, 3);
    write(bytes, name + "exponent", &spot.exponent, 1);
    const float angle =
        units == SpotAngleUnits::Radians ? glm::radians(spot.openingAngle) : spot.openingAngle;
    write(bytes, name + "openingAngle", &angle, 1);
  }
  return bytes;
}

}  // namespace truelight::raster_gl
