#include "ply_check.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> parseType(const std::string& name) {
  if (name == "char" || name == "int8") return Type::Int8;
  if (name == "uchar" || name == "uint8") return Type::UInt8;
  if (name == "short" || name == "int16") return Type::Int16;
  if (name == "ushort" || name == "uint16") return Type::UInt16;
  if (name == "int" || name == "int32") return Type::Int32;
  if (name == "uint" || name == "uint32") return Type::UInt32;
  if (name == "float" || name == "float32") return Type::Float32;
  if (name == "double" || name == "float64") return Type::Float64;
  return std::nullopt;
}

std::size_t sizeOf(Type type) {
  switch (type) {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool isList = false;
  Type countType = Type::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

class BodyReader {
 public:
  BodyReader(const std::string& bytes, std::size_t offset, bool bigEndian)
      : bytes_(bytes), offset_(offset), bigEndian_(bigEndian) {}

  // The value as a double, or nullopt past the end of the file.
  std::optional<double> read(Type type) {
    const std::size_t size = sizeOf(type);
    if (bytes_.size() - offset_ < size) return std::nullopt;
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + offset_, size);
    offset_ += size;
    if (bigEndian_ != (std::endian::native == std::endian::big)) {
      for (std::size_t i = 0; i < size / 2; ++i) std::swap(raw[i], raw[size - 1 - i]);
    }
    return decode(type, raw);
  }

  bool skip(std::uint64_t size) {
    if (bytes_.size() - offset_ < size) return false;
    offset_ += static_cast<std::size_t>(size);
    return true;
  }

 private:
  template <typename T>
  static double as(const unsigned char* raw) {
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return static_cast<double>(value);
  }
  static double decode(Type type, const unsigned char* raw) {
    switch (type) {
      case Type::Int8:
        return as<std::int8_t>(raw);
      case Type::UInt8:
        return as<std::uint8_t>(raw);
      case Type::Int16:
        return as<std::int16_t>(raw);
      case Type::UInt16:
        return as<std::uint16_t>(raw);
      case Type::Int32:
        return as<std::int32_t>(raw);
      case Type::UInt32:
        return as<std::uint32_t>(raw);
      case Type::Float32:
        return as<float>(raw);
      case Type::Float64:
        return as<double>(raw);
    }
    return 0.0;
  }

  const std::string& bytes_;
  std::size_t offset_;
  bool bigEndian_;
};

}  // namespace

void checkPlyFile(const std::filesystem::path& file) {
  const auto fail = [&](const std::string& problem) {
    throw AssetError(file.string() + ": " + problem);
  };
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot open the model file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t headerEnd = bytes.find("end_header");
  if (!bytes.starts_with("ply") || headerEnd == std::string::npos || headerEnd > kMaxHeaderBytes) {
    fail("not a PLY file: no \"ply\" ... \"end_header\" header in its first 64 KiB");
  }
  std::size_t bodyStart = bytes.find('\n', headerEnd);
  if (bodyStart == std::string::npos) fail("the PLY header's end_header line does not end");
  ++bodyStart;

  std::istringstream header(bytes.substr(0, headerEnd));
  std::string line;
  std::string format;
  std::vector<Element> elements;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      Element element;
      if (!(words >> element.name >> element.count)) fail("bad PLY header line: " + line);
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty()) fail("PLY property before any element: " + line);
      Property property;
      std::string first;
      words >> first;
      std::optional<Type> type;
      if (first == "list") {
        std::string countType;
        std::string itemType;
        words >> countType >> itemType >> property.name;
        const auto count = parseType(countType);
        type = parseType(itemType);
        if (!count || !type) fail("bad PLY list property: " + line);
        property.isList = true;
        property.countType = *count;
      } else {
        type = parseType(first);
        words >> property.name;
        if (!type) fail("unknown PLY property type: " + line);
      }
      property.type = *type;
      elements.back().properties.push_back(property);
    }
  }
  if (format == "ascii") return;
  if (format != "binary_little_endian" && format != "binary_big_endian") {
    fail("unknown PLY format \"" + format + "\"");
  }
  std::uint64_t vertexCount = 0;
  for (const Element& element : elements) {
    if (element.name == "vertex") vertexCount = element.count;
  }
  BodyReader body(bytes, bodyStart, format == "binary_big_endian");
  for (const Element& element : elements) {
    const std::string where = "element \"" + element.name + "\" ";
    const bool isFace = element.name == "face";
    if (element.properties.empty()) continue;  // items of no bytes: nothing to read
    for (std::uint64_t item = 0; item < element.count; ++item) {
      for (const Property& property : element.properties) {
        const std::string what =
            where + std::to_string(item) + " (of " + std::to_string(element.count) + ")";
        if (!property.isList) {
          if (!body.skip(sizeOf(property.type))) fail("truncated: the file ends in " + what);
          continue;
        }
        const auto count = body.read(property.countType);
        if (!count || *count < 0) fail("truncated or bad list length in " + what);
        const bool indices =
            isFace && (property.name == "vertex_indices" || property.name == "vertex_index");
        if (!indices) {
          if (!body.skip(static_cast<std::uint64_t>(*count) * sizeOf(property.type))) {
            fail("truncated: the file ends in " + what);
          }
          continue;
        }
        for (std::uint64_t i = 0; i < static_cast<std::uint64_t>(*count); ++i) {
          const auto index = body.read(property.type);
          if (!index) fail("truncated: the file ends in " + what);
          if (!(*index >= 0 && *index < static_cast<double>(vertexCount))) {
            fail(what + " has vertex index " + std::to_string(static_cast<long long>(*index)) +
                 " outside [0, " + std::to_string(vertexCount) + ")");
          }
        }
      }
    }
  }
}

}  // namespace truelight::scenes::detail
