// The values of a PLY body, one at a time, from its ASCII or binary encoding. Both classes give
// the same interface to the body walker (ply_mesh.cpp): beginItem() before each element item,
// value(type) for each scalar (a list's count included), endItem() after it, finish() at the end,
// and where() for messages: "line 12" (ASCII) or "byte 340" (binary). They throw AssetError when
// the file ends early or, for ASCII, when a value is not a number of its type or a line holds
// more or fewer values than its item.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "ply_header.hpp"

namespace truelight::scenes::detail {

class BinaryPlyValues {
 public:
  BinaryPlyValues(std::string_view bytes, const PlyHeader& header);

  void beginItem() {}
  double value(PlyType type);
  void endItem() {}
  // Skips `count` values of `type` (an unused list's items) without reading them.
  void skip(std::uint64_t count, PlyType type);
  void finish() const;
  // The first byte of the value last read (or that could not be read).
  std::string where() const { return "byte " + std::to_string(valueStart_); }
  std::uint64_t remaining() const { return bytes_.size() - offset_; }

 private:
  [[noreturn]] void truncated() const;

  std::string_view bytes_;
  std::size_t offset_;
  std::size_t valueStart_;
  bool swap_;
};

class AsciiPlyValues {
 public:
  AsciiPlyValues(std::string_view bytes, const PlyHeader& header);

  void beginItem();
  double value(PlyType type);
  void endItem();
  void skip(std::uint64_t count, PlyType type);
  void finish();
  std::string where() const { return "line " + std::to_string(line_); }
  std::uint64_t remaining() const { return bytes_.size() - next_; }

 private:
  std::string_view nextToken();

  std::string_view bytes_;
  std::size_t next_;       // the first byte after the current line
  std::string_view rest_;  // what is left of the current line
  std::size_t line_;       // the current line's number
  std::size_t nextLine_;   // the next line's number
};

}  // namespace truelight::scenes::detail
