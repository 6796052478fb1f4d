#include "truelight/reports/suite.hpp"

#include <charconv>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "truelight/data_dir/data_dir.hpp"
#include "truelight/files/strict_json.hpp"

namespace truelight::reports {

std::filesystem::path defaultSuiteFile() {
  return data_dir::dataDir() / "tests/suite/suite.json";
}

namespace {

using nlohmann::json;

class SuiteReader {
 public:
  explicit SuiteReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw std::invalid_argument(file_ + ": " + (pointer.empty() ? "/" : pointer) + ": " + problem);
  }

  void keys(const json& object, const std::string& pointer,
            std::initializer_list<std::string_view> allowed) const {
    try {
      files::refuseUnknownKeys(object, pointer, allowed, file_);
    } catch (const files::InputFileError& e) {
      throw std::invalid_argument(e.what());
    }
  }

  std::string name(const json& value, const std::string& pointer, const char* what) const {
    if (!value.is_string() || value.get<std::string>().empty()) {
      fail(pointer, std::string("expected ") + what + " (a non-empty string)");
    }
    return value.get<std::string>();
  }

  // A non-empty list of distinct non-empty names (allowEmpty: the empty list too).
  std::vector<std::string> names(const json& value, const std::string& pointer, const char* what,
                                 bool allowEmpty) const {
    if (!value.is_array() || (!allowEmpty && value.empty())) {
      fail(pointer, std::string("expected ") + (allowEmpty ? "an array" : "a non-empty array") +
                        " of " + what + " names");
    }
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string at = pointer + "/" + std::to_string(i);
      out.push_back(name(value[i], at, what));
      if (!seen.insert(out.back()).second) fail(at, "\"" + out.back() + "\" is listed twice");
    }
    return out;
  }

 private:
  std::string file_;
};

// "640x360": each side an integer from 1 to 16384.
bool isImageSize(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  const auto side = [&](std::string_view digits) {
    int value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return ec == std::errc() && end == digits.data() + digits.size() && !digits.empty() &&
           value >= 1 && value <= 16384;
  };
  const std::string_view all(text);
  return side(all.substr(0, x)) && side(all.substr(x + 1));
}

SuiteEntry readEntry(const SuiteReader& r, const json& v, const std::string& at,
                     const std::filesystem::path& dir) {
  r.keys(v, at, {"scene", "variants", "cameras"});
  if (!v.contains("scene")) r.fail(at + "/scene", "required: the scene file");
  SuiteEntry e;
  e.scene = (dir / r.name(v["scene"], at + "/scene", "a scene file name")).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(e.scene, ec)) {
    r.fail(at + "/scene", "no such scene file " + e.scene.string());
  }
  e.variants = v.contains("variants") ? r.names(v["variants"], at + "/variants", "variant", false)
                                      : std::vector<std::string>{"default"};
  if (v.contains("cameras")) e.cameras = r.names(v["cameras"], at + "/cameras", "camera", true);
  return e;
}

}  // namespace

Suite parseSuite(const std::string& text, const std::filesystem::path& file) {
  const SuiteReader r(file.string());
  json j;
  try {
    j = files::parseStrictJson(text, file.string());
  } catch (const files::InputFileError& e) {
    throw std::invalid_argument(e.what());
  }
  r.keys(j, "", {"format", "description", "size", "thresholds", "views"});
  if (!j.contains("format") || j["format"] != "truelight-suite/1") {
    r.fail("/format", "expected \"truelight-suite/1\"");
  }
  if (j.contains("description") && !j["description"].is_string()) {
    r.fail("/description", "expected a string");
  }
  Suite suite;
  suite.file = file;
  const auto dir = file.parent_path();
  if (j.contains("size")) {
    suite.size = r.name(j["size"], "/size", "an image size");
    if (!isImageSize(suite.size)) {
      r.fail("/size",
             "expected WIDTHxHEIGHT, each side from 1 to 16384 (got \"" + suite.size + "\")");
    }
  }
  suite.thresholds =
      dir / (j.contains("thresholds") ? r.name(j["thresholds"], "/thresholds", "a file name")
                                      : std::string("thresholds.json"));
  if (!j.contains("views") || !j["views"].is_array() || j["views"].empty()) {
    r.fail("/views",
           "expected a non-empty array of views (a suite that checks nothing passes "
           "nothing)");
  }
  for (std::size_t i = 0; i < j["views"].size(); ++i) {
    suite.entries.push_back(readEntry(r, j["views"][i], "/views/" + std::to_string(i), dir));
  }
  return suite;
}

Suite loadSuite(const std::filesystem::path& file) {
  std::string text;
  try {
    text = files::readBoundedFile(file, files::maxJsonBytes(), "the suite file");
  } catch (const files::InputFileError& e) {
    throw std::invalid_argument(e.what());
  }
  return parseSuite(text, file);
}

}  // namespace truelight::reports
