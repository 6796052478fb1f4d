#include "truelight/files/strict_json.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace truelight::files {

namespace {

// Builds the document as nlohmann's DOM parser does, but stops at the first duplicate key (which
// nlohmann would silently resolve to the last value) and at nesting deeper than kMaxJsonDepth
// (which would let merge patching and copying recurse without bound), remembering where.
template <class Json>
class StrictBuilder {
 public:
  using number_integer_t = typename Json::number_integer_t;
  using number_unsigned_t = typename Json::number_unsigned_t;
  using number_float_t = typename Json::number_float_t;
  using string_t = typename Json::string_t;
  using binary_t = typename Json::binary_t;

  explicit StrictBuilder(Json& root) : root_(root) {}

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
      pointer_ = frame.pointer + "/" + pointerToken(name);
      problem_ = "duplicate key \"" + name + "\" (JSON keeps only one: remove or rename one)";
      return false;
    }
    frame.key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& /*token*/,
                   const nlohmann::detail::exception& error) {
    position_ = position;
    pointer_ = frames_.empty() ? std::string() : childPointer();
    problem_ = stripPrefix(error.what());
    errorId_ = error.id;
    syntax_ = true;
    return false;
  }

  bool syntax() const { return syntax_; }
  int errorId() const { return errorId_; }
  std::size_t position() const { return position_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& problem() const { return problem_; }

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
      pointer_ = pointer;
      problem_ =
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
  bool syntax_ = false;
  int errorId_ = 0;
  std::size_t position_ = 0;
  std::string pointer_;
  std::string problem_;
};

// Line and column (1-based) of the byte before `position`, where nlohmann stopped reading.
std::string lineColumn(const std::string& text, std::size_t position) {
  position = std::min(position, text.size());
  const std::size_t last = position == 0 ? 0 : position - 1;
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i < last; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(last - lineStart + 1);
}

}  // namespace

std::string pointerToken(std::string_view key) {
  std::string token;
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

namespace {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string unknownKeyProblem(std::string_view key,
                              std::initializer_list<std::string_view> allowed) {
  std::string problem = "unknown key \"" + std::string(key) + "\"";
  std::string_view best;
  std::size_t bestDistance = 3;
  if (key.size() <= 64) {
    for (const std::string_view candidate : allowed) {
      const std::size_t d = editDistance(key, candidate);
      if (d < bestDistance) {
        best = candidate;
        bestDistance = d;
      }
    }
  }
  if (!best.empty()) problem += " (did you mean \"" + std::string(best) + "\"?)";
  problem += "; allowed:";
  bool first = true;
  for (const std::string_view candidate : allowed) {
    problem += (first ? " " : ", ") + std::string(candidate);
    first = false;
  }
  return problem;
}

void refuseUnknownKeys(const nlohmann::json& object, const std::string& pointer,
                       std::initializer_list<std::string_view> allowed, const std::string& file) {
  if (!object.is_object()) {
    throw InputFileError(file + ": " + (pointer.empty() ? "/" : pointer) + ": expected an object");
  }
  for (const auto& [key, value] : object.items()) {
    (void)value;
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw InputFileError(file + ": " + pointer + "/" + pointerToken(key) + ": " +
                           unknownKeyProblem(key, allowed));
    }
  }
}

template <class BasicJson>
std::optional<StrictJsonProblem> parseStrictDom(const std::string& text, BasicJson& root) {
  StrictBuilder<BasicJson> builder(root);
  if (BasicJson::sax_parse(text, &builder)) return std::nullopt;
  StrictJsonProblem problem{{}, builder.pointer(), builder.problem(), builder.errorId()};
  if (builder.syntax()) problem.lineColumn = lineColumn(text, builder.position());
  return problem;
}

template std::optional<StrictJsonProblem> parseStrictDom(const std::string&, nlohmann::json&);
template std::optional<StrictJsonProblem> parseStrictDom(const std::string&,
                                                         nlohmann::ordered_json&);

nlohmann::json parseStrictJson(const std::string& text, const std::string& file) {
  nlohmann::json root;
  const std::optional<StrictJsonProblem> failure = parseStrictDom(text, root);
  if (!failure) return root;
  const std::string pointer = failure->pointer.empty() ? "/" : failure->pointer;
  const std::string where = failure->lineColumn.empty() ? file : file + ":" + failure->lineColumn;
  throw InputFileError(where + ": " + pointer + ": " + failure->problem);
}

nlohmann::json readStrictJsonFile(const std::filesystem::path& file, const std::string& what) {
  return readStrictJsonFile(file, what, maxJsonBytes());
}

nlohmann::json readStrictJsonFile(const std::filesystem::path& file, const std::string& what,
                                  std::size_t limit) {
  return parseStrictJson(readBoundedFile(file, limit, what), file.string());
}

}  // namespace truelight::files
