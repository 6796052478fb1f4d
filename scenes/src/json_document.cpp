#include "json_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>

#include "truelight/files/strict_json.hpp"
#include "truelight/scenes/scene_error.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::scenes::detail {
namespace {

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

}  // namespace

static_assert(kMaxJsonDepth == files::kMaxJsonDepth, "the scene format documents this depth");

Json parseJson(const std::string& text, const std::string& file) {
  Json root;
  std::optional<files::StrictJsonProblem> failure = files::parseStrictDom(text, root);
  if (!failure) return root;
  if (failure->syntaxErrorId == 406) failure->problem += " (numbers must be finite)";
  const std::string where = failure->lineColumn.empty() ? file : file + ":" + failure->lineColumn;
  throw SceneError(where, failure->pointer, failure->problem);
}

std::string describeValue(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  constexpr std::size_t kLimit = 40;
  if (text.size() > kLimit) text = text.substr(0, kLimit) + "...";
  if (value.is_number()) return text;
  return std::string(value.type_name()) + " " + text;
}

std::string joinNames(const std::vector<std::string>& names, std::size_t limit) {
  if (names.empty()) return "(none)";
  std::string joined;
  for (std::size_t i = 0; i < names.size() && i < limit; ++i) {
    if (i > 0) joined += ", ";
    joined += names[i];
  }
  if (names.size() > limit) joined += ", ... (" + std::to_string(names.size()) + " in all)";
  return joined;
}

void Node::fail(const std::string& problem) const {
  throw SceneError(*location_, pointer_, problem);
}

void Node::requireObject() const {
  if (!json_->is_object()) fail("expected an object, got " + describeValue(*json_));
}

void Node::requireArray() const {
  if (!json_->is_array()) fail("expected an array, got " + describeValue(*json_));
}

void Node::requireKeys(std::initializer_list<std::string_view> required,
                       std::initializer_list<std::string_view> optional) const {
  requireObject();
  auto allowed = [&](std::string_view key) {
    return std::find(required.begin(), required.end(), key) != required.end() ||
           std::find(optional.begin(), optional.end(), key) != optional.end();
  };
  for (const auto& [key, value] : json_->items()) {
    if (allowed(key)) continue;
    std::vector<std::string> names(required.begin(), required.end());
    names.insert(names.end(), optional.begin(), optional.end());
    Node(value, pointer_ + "/" + pointerToken(key), *location_)
        .fail("unknown key \"" + key + "\"; allowed: " + joinNames(names));
  }
  for (const std::string_view key : required) {
    if (!json_->contains(key)) {
      Node(*json_, pointer_ + "/" + pointerToken(key), *location_)
          .fail("missing required key \"" + std::string(key) + "\"");
    }
  }
}

bool Node::has(std::string_view key) const {
  return json_->contains(key);
}

Node Node::at(std::string_view key) const {
  return Node(json_->at(std::string(key)), pointer_ + "/" + pointerToken(key), *location_);
}

Node Node::at(std::size_t index) const {
  return Node(json_->at(index), pointer_ + "/" + std::to_string(index), *location_);
}

std::vector<std::pair<std::string, Node>> Node::members() const {
  requireObject();
  std::vector<std::pair<std::string, Node>> result;
  result.reserve(json_->size());
  for (const auto& [key, value] : json_->items()) {
    result.emplace_back(key, Node(value, pointer_ + "/" + pointerToken(key), *location_));
  }
  return result;
}

std::string Node::string() const {
  if (!json_->is_string()) fail("expected a string, got " + describeValue(*json_));
  return json_->get<std::string>();
}

bool Node::boolean() const {
  if (!json_->is_boolean()) fail("expected true or false, got " + describeValue(*json_));
  return json_->get<bool>();
}

double Node::number() const {
  if (!json_->is_number()) fail("expected a number, got " + describeValue(*json_));
  const double value = json_->get<double>();
  if (!std::isfinite(value)) fail("numbers must be finite (got " + formatNumber(value) + ")");
  if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
    fail("numbers must fit a float, |x| <= 3.4e38 (got " + formatNumber(value) + ")");
  }
  return value;
}

int Node::integer(int min, int max) const {
  if (!json_->is_number_integer()) fail("expected an integer, got " + describeValue(*json_));
  const std::string range = " in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (json_->is_number_unsigned()) {
    const auto value = json_->get<std::uint64_t>();
    if (value > static_cast<std::uint64_t>(max)) {
      fail("expected an integer" + range + " (got " + std::to_string(value) + ")");
    }
    if (static_cast<std::int64_t>(value) < min) {
      fail("expected an integer" + range + " (got " + std::to_string(value) + ")");
    }
    return static_cast<int>(value);
  }
  const auto value = json_->get<std::int64_t>();
  if (value < min || value > max) {
    fail("expected an integer" + range + " (got " + std::to_string(value) + ")");
  }
  return static_cast<int>(value);
}

glm::dvec3 Node::dvec3() const {
  if (!json_->is_array() || json_->size() != 3) {
    fail("expected an array of 3 numbers, got " + describeValue(*json_));
  }
  return {at(std::size_t{0}).number(), at(1).number(), at(2).number()};
}

glm::vec2 Node::vec2() const {
  if (!json_->is_array() || json_->size() != 2) {
    fail("expected an array of 2 numbers, got " + describeValue(*json_));
  }
  return {at(std::size_t{0}).floatNumber(), at(1).floatNumber()};
}

glm::ivec2 Node::ivec2(int min, int max) const {
  if (!json_->is_array() || json_->size() != 2) {
    fail("expected an array of 2 integers, got " + describeValue(*json_));
  }
  return {at(std::size_t{0}).integer(min, max), at(1).integer(min, max)};
}

std::string Node::stringOr(std::string_view key, std::string fallback) const {
  return has(key) ? at(key).string() : std::move(fallback);
}

bool Node::booleanOr(std::string_view key, bool fallback) const {
  return has(key) ? at(key).boolean() : fallback;
}

int Node::integerOr(std::string_view key, int fallback, int min, int max) const {
  return has(key) ? at(key).integer(min, max) : fallback;
}

}  // namespace truelight::scenes::detail
