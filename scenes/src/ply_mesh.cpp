// The PLY body walker and the mesh it builds (meshes.hpp, readPlyMesh).
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "message_text.hpp"
#include "ply_header.hpp"
#include "ply_values.hpp"
#include "polygon_triangulation.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

using detail::PlyElement;
using detail::PlyHeader;
using detail::PlyProperty;
using detail::PlyType;
using detail::quotedText;

// A face with more corners is refused: ear clipping costs up to the square of the corners.
constexpr std::uint64_t kMaxFaceCorners = 256;

enum class Slot { None, X, Y, Z, NX, NY, NZ, Red, Green, Blue, Alpha, U, V };

const char* slotName(Slot slot) {
  static constexpr const char* kNames[] = {"",    "x",     "y",    "z",     "nx", "ny", "nz",
                                           "red", "green", "blue", "alpha", "u",  "v"};
  return kNames[static_cast<int>(slot)];
}

// Where each vertex property goes, and the factor that brings an integer colour to [0, 1].
struct VertexLayout {
  std::vector<Slot> slots;
  std::vector<float> colorScale;
  bool hasNormals = false;
};

std::optional<Slot> fixedSlot(const std::string& name) {
  static const std::pair<const char*, Slot> kNames[] = {
      {"x", Slot::X},       {"y", Slot::Y},        {"z", Slot::Z},     {"nx", Slot::NX},
      {"ny", Slot::NY},     {"nz", Slot::NZ},      {"red", Slot::Red}, {"green", Slot::Green},
      {"blue", Slot::Blue}, {"alpha", Slot::Alpha}};
  for (const auto& [text, slot] : kNames) {
    if (name == text) return slot;
  }
  return std::nullopt;
}

float colorScale(const PlyProperty& property) {
  switch (property.type) {
    case PlyType::UInt8:
      return 255.0f;
    case PlyType::UInt16:
      return 65535.0f;
    case PlyType::UInt32:
      return 4294967295.0f;
    case PlyType::Float32:
    case PlyType::Float64:
      return 1.0f;
    default:
      throw AssetError("vertex property " + quotedText(property.name) + " is " +
                       detail::plyTypeName(property.type) +
                       "; colours must be uchar, ushort, uint, float or double");
  }
}

void requireAllOrNone(const PlyElement& vertex, std::initializer_list<const char*> names) {
  int present = 0;
  for (const char* name : names) present += vertex.find(name) ? 1 : 0;
  if (present == 0 || present == static_cast<int>(names.size())) return;
  std::string list;
  for (const char* name : names) list += std::string(list.empty() ? "" : ", ") + name;
  throw AssetError("the vertex element has some of " + list + " but not all");
}

VertexLayout vertexLayout(const PlyElement& vertex) {
  for (const char* name : {"x", "y", "z"}) {
    if (!vertex.find(name)) {
      throw AssetError("the vertex element has no property " + std::string(name));
    }
  }
  requireAllOrNone(vertex, {"nx", "ny", "nz"});
  requireAllOrNone(vertex, {"red", "green", "blue"});
  if (vertex.find("alpha") && !vertex.find("red")) {
    throw AssetError("the vertex element has alpha but no red, green, blue");
  }
  VertexLayout layout;
  layout.slots.assign(vertex.properties.size(), Slot::None);
  layout.colorScale.assign(vertex.properties.size(), 1.0f);
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    const PlyProperty& property = vertex.properties[i];
    if (const auto slot = fixedSlot(property.name)) layout.slots[i] = *slot;
  }
  // Texture coordinates: the first pair whose first name appears in the file.
  static constexpr std::pair<const char*, const char*> kUvPairs[] = {
      {"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  std::optional<std::pair<std::size_t, std::size_t>> uv;
  for (std::size_t i = 0; i < vertex.properties.size() && !uv; ++i) {
    for (const auto& [first, second] : kUvPairs) {
      if (vertex.properties[i].name != first) continue;
      const auto partner = vertex.find(second);
      if (!partner) {
        throw AssetError("the vertex element has " + std::string(first) + " but no " + second);
      }
      uv.emplace(i, *partner);
    }
  }
  if (uv) {
    layout.slots[uv->first] = Slot::U;
    layout.slots[uv->second] = Slot::V;
  }
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    const PlyProperty& property = vertex.properties[i];
    const Slot slot = layout.slots[i];
    if (slot == Slot::None) continue;
    if (property.isList) {
      throw AssetError("vertex property " + quotedText(property.name) + " is a list, not a number");
    }
    if (slot >= Slot::Red && slot <= Slot::Alpha) layout.colorScale[i] = colorScale(property);
  }
  layout.hasNormals = vertex.find("nx").has_value();
  return layout;
}

std::optional<std::size_t> faceIndexList(const PlyElement& face) {
  auto index = face.find("vertex_indices");
  if (!index) index = face.find("vertex_index");
  if (!index) return std::nullopt;
  const PlyProperty& property = face.properties[*index];
  if (!property.isList || !detail::plyIsInteger(property.type)) {
    throw AssetError("face property " + quotedText(property.name) +
                     " must be a list of integers (like \"property list uchar int " +
                     property.name + "\")");
  }
  return index;
}

std::string formatValue(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

// Reads the body item by item, keeping the vertices and the faces' corner lists.
template <class Values>
class BodyReader {
 public:
  BodyReader(std::string_view bytes, const PlyHeader& header, const MeshBudget& budget)
      : values_(bytes, header), header_(header), budget_(budget) {}

  void read() {
    const PlyElement* vertex = nullptr;
    for (const PlyElement& element : header_.elements) {
      if (element.name == "vertex") vertex = &element;
    }
    if (vertex == nullptr) throw AssetError("the header declares no vertex element");
    layout_ = vertexLayout(*vertex);
    vertexCount_ = vertex->count;
    checkCounts();
    vertices_.reserve(static_cast<std::size_t>(vertexCount_));
    for (const PlyElement& element : header_.elements) {
      if (element.name == "vertex") {
        readItems(element, [&](const PlyElement& e) { readVertex(e); });
      } else if (element.name == "face") {
        faceList_ = faceIndexList(element);
        if (!faceList_) {
          throw AssetError("header line " + std::to_string(element.headerLine) +
                           ": the face element has no vertex_indices list");
        }
        readItems(element, [&](const PlyElement& e) { readFace(e); });
      } else {
        readItems(element, [&](const PlyElement& e) { skipItem(e); });
      }
    }
    values_.finish();
  }

  bool hasNormals() const { return layout_.hasNormals; }
  std::vector<Vertex>& vertices() { return vertices_; }
  const std::vector<std::uint32_t>& corners() const { return corners_; }
  const std::vector<std::uint16_t>& faceSizes() const { return faceSizes_; }
  std::uint64_t triangleCount() const { return triangles_; }

 private:
  // Declared counts are bounded by the bytes that follow the header (every item takes at least
  // one byte a value, or a value and a separator in ASCII) and the vertices by the budget, so
  // nothing is reserved for items the file cannot hold.
  void checkCounts() const {
    const bool ascii = header_.format == detail::PlyFormat::Ascii;
    const std::uint64_t available = values_.remaining();
    for (const PlyElement& element : header_.elements) {
      std::uint64_t minimum = 0;
      for (const PlyProperty& property : element.properties) {
        minimum +=
            ascii ? 2 : detail::plySize(property.isList ? property.countType : property.type);
      }
      // In ASCII the file's last value needs no separator after it.
      const std::uint64_t room = ascii ? available + 1 : available;
      if (element.count > 0 && element.count > room / minimum) {
        throw AssetError("header line " + std::to_string(element.headerLine) + ": " +
                         std::to_string(element.count) + " " + quotedText(element.name) +
                         " items need at least " + std::to_string(minimum) + " bytes each, but " +
                         byteCountText(available) + " follow the header (a truncated file?)");
      }
    }
    if (vertexCount_ > budget_.verticesLeft() ||
        vertexCount_ > std::numeric_limits<std::uint32_t>::max()) {
      throw AssetError("the header declares " + std::to_string(vertexCount_) +
                       " vertices; the scene's meshes may have " +
                       std::to_string(budget_.verticesLeft()) +
                       " more (TRUELIGHT_MAX_VERTICES raises the limit)");
    }
  }

  template <class ReadOne>
  void readItems(const PlyElement& element, ReadOne readOne) {
    for (std::uint64_t item = 0; item < element.count; ++item) {
      try {
        values_.beginItem();
        readOne(element);
        values_.endItem();
      } catch (const AssetError& error) {
        throw AssetError(values_.where() + " (" + element.name + " " + std::to_string(item) +
                         " of " + std::to_string(element.count) +
                         ", counting from 0): " + error.what());
      }
    }
  }

  std::uint64_t listCount(const PlyProperty& property) {
    const double count = values_.value(property.countType);
    if (count < 0.0) {
      throw AssetError("list " + quotedText(property.name) + " has a negative length (" +
                       formatValue(count) + ")");
    }
    return static_cast<std::uint64_t>(count);
  }

  void skipItem(const PlyElement& element) {
    for (const PlyProperty& property : element.properties) {
      if (property.isList) {
        values_.skip(listCount(property), property.type);
      } else {
        values_.value(property.type);
      }
    }
  }

  void readVertex(const PlyElement& element) {
    Vertex vertex;
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& property = element.properties[i];
      const Slot slot = layout_.slots[i];
      if (property.isList) {
        values_.skip(listCount(property), property.type);
        continue;
      }
      const double raw = values_.value(property.type);
      if (slot == Slot::None) continue;
      const double value = raw / layout_.colorScale[i];
      if (!std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max()) {
        throw AssetError(std::string(slotName(slot)) + " is " + formatValue(value) +
                         "; values must be finite floats");
      }
      const auto f = static_cast<float>(value);
      switch (slot) {
        case Slot::X:
        case Slot::Y:
        case Slot::Z:
          vertex.position[static_cast<int>(slot) - static_cast<int>(Slot::X)] = f;
          break;
        case Slot::NX:
        case Slot::NY:
        case Slot::NZ:
          vertex.normal[static_cast<int>(slot) - static_cast<int>(Slot::NX)] = f;
          break;
        case Slot::Red:
        case Slot::Green:
        case Slot::Blue:
        case Slot::Alpha:
          if (f < 0.0f) throw AssetError(std::string(slotName(slot)) + " is negative");
          vertex.color[static_cast<int>(slot) - static_cast<int>(Slot::Red)] =
              static_cast<float>(raw) / layout_.colorScale[i];
          break;
        case Slot::U:
        case Slot::V:
          vertex.uv[static_cast<int>(slot) - static_cast<int>(Slot::U)] = f;
          break;
        case Slot::None:
          break;
      }
    }
    vertices_.push_back(vertex);
  }

  void readFace(const PlyElement& element) {
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& property = element.properties[i];
      if (!property.isList) {
        values_.value(property.type);
        continue;
      }
      const std::uint64_t count = listCount(property);
      if (i != faceList_) {
        values_.skip(count, property.type);
        continue;
      }
      if (count > kMaxFaceCorners) {
        throw AssetError("a face of " + std::to_string(count) + " corners; at most " +
                         std::to_string(kMaxFaceCorners) +
                         " are read (triangulate the model when exporting it)");
      }
      const std::size_t first = corners_.size();
      for (std::uint64_t corner = 0; corner < count; ++corner) {
        const double index = values_.value(property.type);
        if (!(index >= 0.0 && index < static_cast<double>(vertexCount_))) {
          corners_.resize(first);
          throw AssetError("vertex index " + formatValue(index) + " is outside [0, " +
                           std::to_string(vertexCount_) + ") (the file declares " +
                           std::to_string(vertexCount_) + " vertices)");
        }
        corners_.push_back(static_cast<std::uint32_t>(index));
      }
      if (count < 3) {
        corners_.resize(first);  // a point or an edge: nothing to draw
        continue;
      }
      faceSizes_.push_back(static_cast<std::uint16_t>(count));
      triangles_ += count - 2;
      if (triangles_ > budget_.trianglesLeft()) {
        throw AssetError("the faces so far make " + std::to_string(triangles_) +
                         " triangles; the scene's meshes may have " +
                         std::to_string(budget_.trianglesLeft()) +
                         " more (TRUELIGHT_MAX_TRIANGLES raises the limit)");
      }
    }
  }

  Values values_;
  const PlyHeader& header_;
  const MeshBudget& budget_;
  VertexLayout layout_;
  std::uint64_t vertexCount_ = 0;
  std::optional<std::size_t> faceList_;
  std::vector<Vertex> vertices_;
  std::vector<std::uint32_t> corners_;
  std::vector<std::uint16_t> faceSizes_;
  std::uint64_t triangles_ = 0;
};

glm::vec3 flatNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 n = glm::cross(glm::dvec3(b - a), glm::dvec3(c - a));
  const double length = glm::length(n);
  return length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f);
}

template <class Values>
Mesh buildMesh(std::string_view bytes, const PlyHeader& header, MeshBudget& budget) {
  BodyReader<Values> reader(bytes, header, budget);
  reader.read();
  std::vector<Vertex>& vertices = reader.vertices();
  const bool flat = !reader.hasNormals();
  const std::uint64_t triangles = reader.triangleCount();
  budget.take(flat ? 3 * triangles : vertices.size(), triangles, "the model");
  Mesh mesh;
  mesh.indices.reserve(static_cast<std::size_t>(3 * triangles));
  if (flat) mesh.vertices.reserve(static_cast<std::size_t>(3 * triangles));
  std::vector<glm::vec3> polygon;
  std::vector<std::array<int, 3>> cuts;
  std::size_t first = 0;
  for (const std::uint16_t size : reader.faceSizes()) {
    const std::uint32_t* face = reader.corners().data() + first;
    first += size;
    polygon.clear();
    for (int c = 0; c < size; ++c) polygon.push_back(vertices[face[c]].position);
    cuts.clear();
    detail::triangulatePolygon(polygon, cuts);
    for (const auto& cut : cuts) {
      if (!flat) {
        for (const int c : cut) mesh.indices.push_back(face[c]);
        continue;
      }
      const auto next = static_cast<std::uint32_t>(mesh.vertices.size());
      const glm::vec3 normal = flatNormal(polygon[cut[0]], polygon[cut[1]], polygon[cut[2]]);
      for (const int c : cut) {
        Vertex corner = vertices[face[c]];
        corner.normal = normal;
        mesh.vertices.push_back(corner);
      }
      mesh.indices.insert(mesh.indices.end(), {next, next + 1, next + 2});
    }
  }
  if (!flat) mesh.vertices = std::move(vertices);
  return mesh;
}

}  // namespace

Mesh readPlyMesh(std::string_view bytes, MeshBudget& budget) {
  const PlyHeader header = detail::parsePlyHeader(bytes);
  if (header.format == detail::PlyFormat::Ascii) {
    return buildMesh<detail::AsciiPlyValues>(bytes, header, budget);
  }
  return buildMesh<detail::BinaryPlyValues>(bytes, header, budget);
}

}  // namespace truelight::scenes
