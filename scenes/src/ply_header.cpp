#include "ply_header.hpp"

#include <charconv>

#include "message_text.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

std::optional<PlyType> parseType(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::Int8;
  if (name == "uchar" || name == "uint8") return PlyType::UInt8;
  if (name == "short" || name == "int16") return PlyType::Int16;
  if (name == "ushort" || name == "uint16") return PlyType::UInt16;
  if (name == "int" || name == "int32") return PlyType::Int32;
  if (name == "uint" || name == "uint32") return PlyType::UInt32;
  if (name == "float" || name == "float32") return PlyType::Float32;
  if (name == "double" || name == "float64") return PlyType::Float64;
  return std::nullopt;
}

class HeaderParser {
 public:
  explicit HeaderParser(std::string_view bytes)
      : bytes_(bytes.substr(0, std::min(bytes.size(), kMaxPlyHeaderBytes))) {}

  PlyHeader parse() {
    std::vector<std::string_view> words;
    if (!nextLine(words) || words.size() != 1 || words[0] != "ply" || !exactLine_) {
      throw AssetError("not a PLY file: its first line is not \"ply\"");
    }
    bool hasFormat = false;
    while (nextLine(words)) {
      if (words.empty()) continue;
      const std::string_view keyword = words[0];
      if (keyword == "comment" || keyword == "obj_info") continue;
      if (keyword == "format") {
        readFormat(words, hasFormat);
      } else if (keyword == "element") {
        if (!hasFormat) fail("an element before the format line");
        readElement(words);
      } else if (keyword == "property") {
        readProperty(words);
      } else if (keyword == "end_header") {
        if (words.size() != 1) fail("end_header followed by " + quotedText(words[1]));
        if (!hasFormat) fail("no format line before end_header");
        header_.bodyOffset = position_;
        header_.bodyLine = line_ + 1;
        for (const PlyElement& element : header_.elements) {
          if (element.properties.empty() && element.count > 0) {
            throw AssetError("header line " + std::to_string(element.headerLine) + ": element " +
                             quotedText(element.name) + " has no properties");
          }
        }
        return std::move(header_);
      } else {
        fail("unknown header keyword " + quotedText(keyword) +
             " (allowed: format, element, property, comment, obj_info, end_header)");
      }
    }
    throw AssetError("the PLY header has no end_header line in the first " +
                     std::to_string(kMaxPlyHeaderBytes / 1024) +
                     " KiB (a truncated file, or not PLY)");
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw AssetError("header line " + std::to_string(line_) + ": " + problem);
  }

  // The next line's words (split at spaces and tabs); false at the end of the header bytes
  // (a line that does not end there does not count).
  bool nextLine(std::vector<std::string_view>& words) {
    words.clear();
    const std::size_t end = bytes_.find('\n', position_);
    if (end == std::string_view::npos) return false;
    std::string_view text = bytes_.substr(position_, end - position_);
    position_ = end + 1;
    ++line_;
    if (text.ends_with('\r')) text.remove_suffix(1);
    exactLine_ = text.find_first_of(" \t") == std::string_view::npos;
    std::size_t at = 0;
    while (at < text.size()) {
      const std::size_t start = text.find_first_not_of(" \t", at);
      if (start == std::string_view::npos) break;
      const std::size_t stop = std::min(text.find_first_of(" \t", start), text.size());
      words.push_back(text.substr(start, stop - start));
      at = stop;
    }
    return true;
  }

  void readFormat(const std::vector<std::string_view>& words, bool& hasFormat) {
    if (hasFormat) fail("a second format line");
    if (words.size() != 3) fail("expected \"format ascii 1.0\" (or binary_little_endian, ...)");
    if (words[1] == "ascii") {
      header_.format = PlyFormat::Ascii;
    } else if (words[1] == "binary_little_endian") {
      header_.format = PlyFormat::BinaryLittleEndian;
    } else if (words[1] == "binary_big_endian") {
      header_.format = PlyFormat::BinaryBigEndian;
    } else {
      fail("unknown format " + quotedText(words[1]) +
           " (allowed: ascii, binary_little_endian, binary_big_endian)");
    }
    if (words[2] != "1.0") fail("unsupported PLY version " + quotedText(words[2]) + " (only 1.0)");
    hasFormat = true;
  }

  void readElement(const std::vector<std::string_view>& words) {
    if (words.size() != 3) fail("expected \"element NAME COUNT\"");
    PlyElement element;
    element.name = std::string(words[1]);
    element.headerLine = line_;
    const std::string_view count = words[2];
    const auto [end, error] =
        std::from_chars(count.data(), count.data() + count.size(), element.count);
    if (error != std::errc() || end != count.data() + count.size()) {
      fail("element " + quotedText(words[1]) + ": the count " + quotedText(count) +
           " is not a non-negative integer below 2^64");
    }
    for (const PlyElement& other : header_.elements) {
      if (other.name == element.name) fail("a second element named " + quotedText(element.name));
    }
    header_.elements.push_back(std::move(element));
  }

  void readProperty(const std::vector<std::string_view>& words) {
    if (header_.elements.empty()) fail("a property before any element");
    PlyProperty property;
    if (words.size() >= 2 && words[1] == "list") {
      if (words.size() != 5) fail("expected \"property list COUNT_TYPE ITEM_TYPE NAME\"");
      const auto countType = parseType(words[2]);
      const auto itemType = parseType(words[3]);
      if (!countType) fail("unknown type " + quotedText(words[2]));
      if (!itemType) fail("unknown type " + quotedText(words[3]));
      if (!plyIsInteger(*countType)) fail("a list's count type must be an integer type");
      property.isList = true;
      property.countType = *countType;
      property.type = *itemType;
      property.name = std::string(words[4]);
    } else {
      if (words.size() != 3) fail("expected \"property TYPE NAME\"");
      const auto type = parseType(words[1]);
      if (!type) fail("unknown type " + quotedText(words[1]));
      property.type = *type;
      property.name = std::string(words[2]);
    }
    PlyElement& element = header_.elements.back();
    if (element.find(property.name)) {
      fail("element " + quotedText(element.name) + " has a second property named " +
           quotedText(property.name));
    }
    element.properties.push_back(std::move(property));
  }

  std::string_view bytes_;
  std::size_t position_ = 0;
  std::size_t line_ = 0;
  bool exactLine_ = false;
  PlyHeader header_;
};

}  // namespace

std::size_t plySize(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

bool plyIsInteger(PlyType type) {
  return type != PlyType::Float32 && type != PlyType::Float64;
}

const char* plyTypeName(PlyType type) {
  switch (type) {
    case PlyType::Int8:
      return "char";
    case PlyType::UInt8:
      return "uchar";
    case PlyType::Int16:
      return "short";
    case PlyType::UInt16:
      return "ushort";
    case PlyType::Int32:
      return "int";
    case PlyType::UInt32:
      return "uint";
    case PlyType::Float32:
      return "float";
    case PlyType::Float64:
      return "double";
  }
  return "?";
}

std::optional<std::size_t> PlyElement::find(std::string_view property) const {
  for (std::size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].name == property) return i;
  }
  return std::nullopt;
}

PlyHeader parsePlyHeader(std::string_view bytes) {
  return HeaderParser(bytes).parse();
}

}  // namespace truelight::scenes::detail
