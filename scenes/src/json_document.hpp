// Strict JSON reading for the scene loader: a parser that refuses duplicate keys and deep
// nesting, and Node, a value with its JSON pointer that turns every type or range problem into
// a SceneError.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "truelight/files/strict_json.hpp"

namespace truelight::scenes::detail {

using Json = nlohmann::ordered_json;

// Parses `text` (one JSON value, nothing after it) with files::parseStrictDom. Throws
// SceneError: syntax errors and non-finite numbers located at `file`:LINE:COLUMN, duplicate keys
// and nesting deeper than kMaxJsonDepth at their JSON pointer.
Json parseJson(const std::string& text, const std::string& file);

// RFC 6901: "~" -> "~0", "/" -> "~1".
using files::pointerToken;

// A short, single-line rendering of a value for messages.
std::string describeValue(const Json& value);

// "a, b, c" (at most `limit` names, then "...").
std::string joinNames(const std::vector<std::string>& names, std::size_t limit = 24);

class Node {
 public:
  Node(const Json& json, std::string pointer, const std::string& location)
      : json_(&json), pointer_(std::move(pointer)), location_(&location) {}

  const Json& json() const { return *json_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& location() const { return *location_; }
  [[noreturn]] void fail(const std::string& problem) const;

  bool isNull() const { return json_->is_null(); }
  bool isString() const { return json_->is_string(); }
  bool isNumber() const { return json_->is_number(); }

  // Object access. has/at/members require an object (checked by requireObject).
  void requireObject() const;
  void requireArray() const;
  // Refuses keys outside required + optional (naming the allowed ones) and missing required keys.
  void requireKeys(std::initializer_list<std::string_view> required,
                   std::initializer_list<std::string_view> optional) const;
  bool has(std::string_view key) const;
  Node at(std::string_view key) const;
  Node at(std::size_t index) const;
  std::size_t size() const { return json_->size(); }
  std::vector<std::pair<std::string, Node>> members() const;  // in file order

  std::string string() const;
  bool boolean() const;
  double number() const;  // finite and within float range
  float floatNumber() const { return static_cast<float>(number()); }
  int integer(int min, int max) const;
  glm::dvec3 dvec3() const;  // [x, y, z]
  glm::vec2 vec2() const;    // [x, y]
  glm::ivec2 ivec2(int min, int max) const;

  // Value-with-default helpers for an object's optional members.
  std::string stringOr(std::string_view key, std::string fallback) const;
  bool booleanOr(std::string_view key, bool fallback) const;
  int integerOr(std::string_view key, int fallback, int min, int max) const;

 private:
  const Json* json_;
  std::string pointer_;
  const std::string* location_;
};

}  // namespace truelight::scenes::detail
