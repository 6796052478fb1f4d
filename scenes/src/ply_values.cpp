#include "ply_values.hpp"

#include <bit>
#include <charconv>
#include <cstring>
#include <limits>

#include "message_text.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

template <typename T>
double decode(const char* raw, bool swap) {
  unsigned char copy[sizeof(T)];
  std::memcpy(copy, raw, sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(copy[i], copy[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, copy, sizeof(T));
  return static_cast<double>(value);
}

std::pair<std::int64_t, std::int64_t> integerRange(PlyType type) {
  switch (type) {
    case PlyType::Int8:
      return {-128, 127};
    case PlyType::UInt8:
      return {0, 255};
    case PlyType::Int16:
      return {-32768, 32767};
    case PlyType::UInt16:
      return {0, 65535};
    case PlyType::Int32:
      return {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()};
    default:
      return {0, std::numeric_limits<std::uint32_t>::max()};
  }
}

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

BinaryPlyValues::BinaryPlyValues(std::string_view bytes, const PlyHeader& header)
    : bytes_(bytes),
      offset_(header.bodyOffset),
      valueStart_(header.bodyOffset),
      swap_((header.format == PlyFormat::BinaryBigEndian) !=
            (std::endian::native == std::endian::big)) {}

void BinaryPlyValues::truncated() const {
  throw AssetError("the file ends here, inside this item (a truncated file?)");
}

double BinaryPlyValues::value(PlyType type) {
  const std::size_t size = plySize(type);
  valueStart_ = offset_;
  if (bytes_.size() - offset_ < size) truncated();
  const char* raw = bytes_.data() + offset_;
  offset_ += size;
  switch (type) {
    case PlyType::Int8:
      return decode<std::int8_t>(raw, false);
    case PlyType::UInt8:
      return decode<std::uint8_t>(raw, false);
    case PlyType::Int16:
      return decode<std::int16_t>(raw, swap_);
    case PlyType::UInt16:
      return decode<std::uint16_t>(raw, swap_);
    case PlyType::Int32:
      return decode<std::int32_t>(raw, swap_);
    case PlyType::UInt32:
      return decode<std::uint32_t>(raw, swap_);
    case PlyType::Float32:
      return decode<float>(raw, swap_);
    case PlyType::Float64:
      return decode<double>(raw, swap_);
  }
  return 0.0;
}

void BinaryPlyValues::skip(std::uint64_t count, PlyType type) {
  valueStart_ = offset_;
  if (count > remaining() / plySize(type)) truncated();
  offset_ += static_cast<std::size_t>(count * plySize(type));
}

void BinaryPlyValues::finish() const {
  if (offset_ != bytes_.size()) {
    throw AssetError(std::to_string(bytes_.size() - offset_) +
                     " bytes follow the last element (the header's counts are too small?)");
  }
}

AsciiPlyValues::AsciiPlyValues(std::string_view bytes, const PlyHeader& header)
    : bytes_(bytes),
      next_(header.bodyOffset),
      line_(header.bodyLine - 1),
      nextLine_(header.bodyLine) {}

void AsciiPlyValues::beginItem() {
  while (true) {
    if (next_ >= bytes_.size()) {
      throw AssetError("the file ends before this item (a truncated file?)");
    }
    const std::size_t end = std::min(bytes_.find('\n', next_), bytes_.size());
    rest_ = bytes_.substr(next_, end - next_);
    next_ = end + 1;
    line_ = nextLine_++;
    while (!rest_.empty() && isBlank(rest_.front())) rest_.remove_prefix(1);
    if (!rest_.empty()) return;
  }
}

std::string_view AsciiPlyValues::nextToken() {
  while (!rest_.empty() && isBlank(rest_.front())) rest_.remove_prefix(1);
  if (rest_.empty()) {
    throw AssetError("the line ends before this item's last value");
  }
  std::size_t length = 0;
  while (length < rest_.size() && !isBlank(rest_[length])) ++length;
  const std::string_view token = rest_.substr(0, length);
  rest_.remove_prefix(length);
  return token;
}

double AsciiPlyValues::value(PlyType type) {
  std::string_view token = nextToken();
  const std::string_view text = token;
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  const char* end = token.data() + token.size();
  if (plyIsInteger(type)) {
    std::int64_t value = 0;
    const auto result = std::from_chars(token.data(), end, value);
    const auto [min, max] = integerRange(type);
    if (result.ec != std::errc() || result.ptr != end || value < min || value > max) {
      throw AssetError(quotedText(text) + " is not a valid " + plyTypeName(type) +
                       " (an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                       "])");
    }
    return static_cast<double>(value);
  }
  double value = 0.0;
  const auto result = std::from_chars(token.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) {
    throw AssetError(quotedText(text) + " is not a number (the property is " + plyTypeName(type) +
                     ")");
  }
  return value;
}

void AsciiPlyValues::endItem() {
  while (!rest_.empty() && isBlank(rest_.front())) rest_.remove_prefix(1);
  if (!rest_.empty()) {
    throw AssetError("the line holds more values than the header declares for the element (" +
                     quotedText(rest_) + " is left)");
  }
}

void AsciiPlyValues::skip(std::uint64_t count, PlyType type) {
  for (std::uint64_t i = 0; i < count; ++i) value(type);
}

void AsciiPlyValues::finish() {
  while (next_ < bytes_.size()) {
    const std::size_t end = std::min(bytes_.find('\n', next_), bytes_.size());
    std::string_view text = bytes_.substr(next_, end - next_);
    next_ = end + 1;
    line_ = nextLine_++;
    while (!text.empty() && isBlank(text.front())) text.remove_prefix(1);
    if (!text.empty()) {
      throw AssetError("line " + std::to_string(line_) + ": " + quotedText(text) +
                       " follows the last element (the header's counts are too small?)");
    }
  }
}

}  // namespace truelight::scenes::detail
