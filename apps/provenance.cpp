#include "provenance.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "render_request.hpp"
#include "truelight/grading/content_hash.hpp"
#include "truelight/raster_gl/scene_renderer.hpp"
#include "truelight/reports/junit.hpp"
#include "truelight/rt_reference/embree_device.hpp"

namespace truelight::apps {

namespace fs = std::filesystem;

namespace {

std::vector<std::string>& arguments() {
  static std::vector<std::string> args;
  return args;
}

std::string shellQuoted(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789-_./=:,+@%") == std::string::npos) {
    return arg;
  }
  std::string out = "'";
  for (const char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  std::array<char, 32> buffer{};
  if (gmtime_r(&now, &utc) == nullptr ||
      std::strftime(buffer.data(), buffer.size(), "%Y-%m-%dT%H:%M:%SZ", &utc) == 0) {
    return "?";
  }
  return buffer.data();
}

std::string absoluteText(const fs::path& path) {
  std::error_code ec;
  const fs::path full = fs::absolute(path, ec);
  return (ec ? path : full.lexically_normal()).string();
}

std::string fileHash(const fs::path& file) {
  try {
    return grading::fileSha256(file);
  } catch (const std::runtime_error& e) {
    throw BadInput(e.what());
  }
}

// The shortest text that reads back as `v` (as junit.xml writes the thresholds).
std::string shortest(double v) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("nan");
}

// Letters, digits, '_' and '-' in parts joined by '.', at most kMaxCopiedKeyLength in all.
bool isDottedName(const std::string& key) {
  if (key.empty() || key.size() > kMaxCopiedKeyLength || key.front() == '.' || key.back() == '.')
    return false;
  char previous = 0;
  for (const char c : key) {
    const bool word = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (!word && !(c == '.' && previous != '.')) return false;
    previous = c;
  }
  return true;
}

}  // namespace

void recordCommandLine(int argc, const char* const* argv) {
  arguments().assign(argv, argv + argc);
}

std::string commandLine() {
  std::string out;
  for (const std::string& arg : arguments()) out += (out.empty() ? "" : " ") + shellQuoted(arg);
  return out;
}

std::string folderSha256(const fs::path& folder) {
  std::vector<std::pair<std::string, fs::path>> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec) || it->is_symlink(ec)) continue;
    if (files.size() == kMaxHashedFiles) {
      throw BadInput(folder.string() + ": more than " + std::to_string(kMaxHashedFiles) +
                     " files, not hashed (a shader folder holds a few)");
    }
    files.emplace_back(it->path().lexically_relative(folder).generic_string(), it->path());
  }
  if (ec) throw BadInput(folder.string() + ": cannot be listed: " + ec.message());
  std::sort(files.begin(), files.end());
  grading::Sha256 h;
  std::vector<char> buffer(1 << 16);
  for (const auto& [name, path] : files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw BadInput(path.string() + ": cannot be read");
    h.update(name.c_str(), name.size() + 1);
    const std::string size = std::to_string(fs::file_size(path, ec));
    h.update(size.c_str(), size.size() + 1);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      h.update(buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
  }
  return h.hex();
}

std::string embreeVersion() {
  const rt::EmbreeDevice device("threads=1");
  const ssize_t v = rtcGetDeviceProperty(device.handle(), RTC_DEVICE_PROPERTY_VERSION);
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
         std::to_string(v % 100);
}

reports::Provenance toolProvenance() {
  reports::Provenance p;
  p.set("truelight.version", TRUELIGHT_VERSION);
  p.set("truelight.commit", TRUELIGHT_COMMIT);
  p.set("command", commandLine());
  p.set("date", utcNow());
  p.set("host", reports::junitHostname());
  return p;
}

void addThresholdsProvenance(reports::Provenance& p, const fs::path& file,
                             const reports::Thresholds& values) {
  p.set("thresholds.file", absoluteText(file));
  p.set("thresholds.sha256", fileHash(file));
  p.set("thresholds.stableMaxError", shortest(values.stableMaxError));
  p.set("thresholds.unstableTolerance", shortest(values.unstableTolerance));
  p.set("thresholds.unstableMaxFraction", shortest(values.unstableMaxFraction));
}

reports::Provenance runProvenance(const RunFiles& files) {
  reports::Provenance p = toolProvenance();
  p.set("embree.version", embreeVersion());
  if (!files.suite.empty()) {
    p.set("suite.file", absoluteText(files.suite));
    p.set("suite.sha256", fileHash(files.suite));
  }
  addThresholdsProvenance(p, files.thresholds, files.values);
  const fs::path shaders =
      files.shaders.empty() ? raster_gl::defaultShaderDir() : fs::path(files.shaders);
  p.set("shaders.folder", absoluteText(shaders));
  // A folder that is not there is the render's to report (BadInput, before any view).
  if (fs::is_directory(shaders)) p.set("shaders.sha256", folderSha256(shaders));
  return p;
}

void addImageProvenance(reports::ViewResult& view, const std::string& role, const fs::path& file,
                        const images::LayeredImage& image) {
  view.provenance.set(role + ".file", absoluteText(file));
  view.provenance.set(role + ".sha256", fileHash(file));
  // The attributes come from a stranger's file: only names that read as provenance keys go on,
  // so that every report format (JSON, HTML, JUnit, an EXR attribute name) can carry them.
  std::size_t copied = 0;
  for (const auto& [key, value] : image.attributes()) {
    if (copied == kMaxCopiedAttributes) break;
    // What a layer means (`layer.mask.Y`) is not what made the file.
    if (!isDottedName(key) || key.rfind("layer.", 0) == 0) continue;
    view.provenance.set(role + "." + key, value);
    ++copied;
  }
}

void addSceneProvenance(reports::ViewResult& view, const scenes::Scene& scene) {
  reports::Provenance p;
  p.set("scene.file", absoluteText(scene.file));
  p.set("scene.variant", scene.variant);
  p.set("scene.sha256", fileHash(scene.file));
  try {
    p.set("scene.contentSha256", grading::sceneContentHash(scene));
  } catch (const std::runtime_error& e) {
    throw BadInput(e.what());
  }
  for (const auto& [name, value] : view.provenance.entries) p.set(name, value);
  view.provenance = std::move(p);
}

}  // namespace truelight::apps
