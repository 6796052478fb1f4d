// The header of a PLY file (http://paulbourke.net/dataformats/ply/): its format and the
// elements it declares, each with its count and properties. Parsed strictly: anything the format
// does not define is refused with its line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace truelight::scenes::detail {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t plySize(PlyType type);
bool plyIsInteger(PlyType type);
const char* plyTypeName(PlyType type);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // the items' type, for a list
  bool isList = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t headerLine = 0;  // where it is declared, 1-based

  std::optional<std::size_t> find(std::string_view property) const;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t bodyOffset = 0;  // the first byte after the end_header line
  std::size_t bodyLine = 0;    // the line number of that byte, 1-based
};

inline constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;

// Throws AssetError("problem") (without the file name, which the caller adds).
PlyHeader parsePlyHeader(std::string_view bytes);

}  // namespace truelight::scenes::detail
