#include "json_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "truelight/scenes/scene_error.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::scenes::detail {
namespace {

// Builds the document like nlohmann's own DOM parser, but stops at the first duplicate key (which
// nlohmann would silently resolve to the last value) and at nesting deeper than kMaxJsonDepth
// (which would let merge patching and copying recurse without bound).
class StrictDomBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  explicit StrictDomBuilder(Json& root) : root_(root) {}

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool value) { return add(Json(value)); }
  bool number_integer(number_integer_t value) { return add(Json(value)); }
  bool number_unsigned(number_unsigned_t value) { return add(Json(value)); }
  bool number_float(number_float_t value, const string_t& /*text*/) { return add(Json(value)); }
  bool string(string_t& value) { return add(Json(std::move(value))); }
  bool binary(binary_t& value) { return add(Json::binary(std::move(value))); }
  bool start_object(std::size_t /*elements*/) { return open(Json::object()); }
  bool start_array(std::size_t /*elements*/) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& name) {
    Frame& frame = frames_.back();
    if (frame.node->contains(name)) {
      errorPointer_ = frame.pointer + "/" + pointerToken(name);
      errorProblem_ = "duplicate key \"" + name + "\" (JSON keeps only one; remove or rename one)";
      return false;
    }
    frame.key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& /*lastToken*/,
                   const nlohmann::detail::exception& error) {
    errorPosition_ = position;
    errorPointer_ = frames_.empty() ? std::string() : childPointer();
    errorProblem_ = stripPrefix(error.what());
    if (error.id == 406) errorProblem_ += " (numbers must be finite)";
    syntaxError_ = true;
    return false;
  }

  bool syntaxError() const { return syntaxError_; }
  std::size_t errorPosition() const { return errorPosition_; }
  const std::string& errorPointer() const { return errorPointer_; }
  const std::string& errorProblem() const { return errorProblem_; }

 private:
  struct Frame {
    Json* node;
    std::string pointer;
    std::string key;  // the member being read, in an object
  };

  std::string childPointer() const {
    const Frame& frame = frames_.back();
    if (frame.node->is_array()) return frame.pointer + "/" + std::to_string(frame.node->size());
    return frame.pointer + "/" + pointerToken(frame.key);
  }

  // Where the next value goes; its pointer is childPointer() (or "" for the root).
  Json* add(Json value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& parent = *frames_.back().node;
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    Json& slot = parent[frames_.back().key];
    slot = std::move(value);
    return &slot;
  }

  bool open(Json container) {
    std::string pointer = frames_.empty() ? std::string() : childPointer();
    if (frames_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      errorPointer_ = pointer;
      errorProblem_ =
          "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
      return false;
    }
    Json* node = add(std::move(container));
    frames_.push_back({node, std::move(pointer), {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  // "[json.exception.parse_error.101] parse error at line 1, column 2: problem" -> "problem".
  static std::string stripPrefix(std::string message) {
    if (message.starts_with("[json.exception.")) {
      const std::size_t end = message.find("] ");
      if (end != std::string::npos) message.erase(0, end + 2);
    }
    if (message.starts_with("parse error at line ")) {
      const std::size_t end = message.find(": ");
      if (end != std::string::npos) message.erase(0, end + 2);
    }
    return message;
  }

  Json& root_;
  std::vector<Frame> frames_;
  bool syntaxError_ = false;
  std::size_t errorPosition_ = 0;
  std::string errorPointer_;
  std::string errorProblem_;
};

// Line and column (1-based) of the byte before `position`, where nlohmann stopped reading.
std::string lineColumn(const std::string& text, std::size_t position) {
  position = std::min(position, text.size());
  const std::size_t last = position == 0 ? 0 : position - 1;
  std::size_t line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < last; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(last - lineStart + 1);
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

}  // namespace

Json parseJson(const std::string& text, const std::string& file) {
  Json root;
  StrictDomBuilder builder(root);
  if (Json::sax_parse(text, &builder)) return root;
  if (builder.syntaxError()) {
    throw SceneError(file + ":" + lineColumn(text, builder.errorPosition()), builder.errorPointer(),
                     builder.errorProblem());
  }
  throw SceneError(file, builder.errorPointer(), builder.errorProblem());
}

std::string pointerToken(std::string_view key) {
  std::string token;
  token.reserve(key.size());
  for (const char c : key) {
    if (c == '~') {
      token += "~0";
    } else if (c == '/') {
      token += "~1";
    } else {
      token += c;
    }
  }
  return token;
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
