#include "truelight/reports/junit.hpp"

#include <unistd.h>

#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <ctime>
#include <sstream>
#include <system_error>

#include "truelight/files/safe_text.hpp"

namespace truelight::reports {

namespace fs = std::filesystem;

namespace {

std::string escape(const std::string& text) {
  return files::escapeMarkup(text);
}

// Seconds as Jenkins' SUREFIRE_TIME and Ant's xs:decimal take them: no exponent, no sign.
std::string seconds(double s) {
  if (!std::isfinite(s) || s < 0.0) s = 0.0;
  std::array<char, 64> buffer{};
  const auto [end, ec] =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), s, std::chars_format::fixed, 3);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("0");
}

// The shortest text that reads back as `v`, as the thresholds file may have written it.
std::string number(double v) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("nan");
}

void property(std::ostringstream& x, const std::string& name, const std::string& value) {
  x << "      <property name=\"" << escape(name) << "\" value=\"" << escape(value) << "\"/>\n";
}

void properties(std::ostringstream& x, const Thresholds& t, const Provenance& provenance) {
  x << "    <properties>\n";
  property(x, "truelight.version", TRUELIGHT_VERSION);
  property(x, "thresholds.stableMaxError", number(t.stableMaxError));
  property(x, "thresholds.unstableTolerance", number(t.unstableTolerance));
  property(x, "thresholds.unstableMaxFraction", number(t.unstableMaxFraction));
  property(x, "timestamp.zone", "UTC");
  for (const auto& [name, value] : provenance.entries) {
    // Written above already (the same values: the thresholds the run loaded).
    const bool written = name == "truelight.version" || name == "thresholds.stableMaxError" ||
                         name == "thresholds.unstableTolerance" ||
                         name == "thresholds.unstableMaxFraction";
    if (!written) property(x, name, value);
  }
  x << "    </properties>\n";
}

// Element text: escaped, line feeds kept as they are (escapeMarkup writes every one as "&#10;",
// and escapes '&' itself, so that each "&#10;" it writes is a line feed).
std::string text(const std::string& content) {
  std::string out = escape(content);
  for (std::size_t at = out.find("&#10;"); at != std::string::npos; at = out.find("&#10;", at + 1))
    out.replace(at, 5, "\n");
  return out;
}

// What a person reads under the test case besides the failure: the reading it was judged under,
// the files, and the heat map attached on its own line (the form GitLab and Jenkins'
// junit-attachments parse). For a view that could not be judged, why.
std::string systemOut(const ViewResult& v, const fs::path& reportDir) {
  std::string scene;
  for (const auto& [name, value] : v.provenance.entries) {
    if (name.rfind("scene.", 0) == 0) scene += name + ": " + value + "\n";
  }
  if (!v.error.empty()) {
    std::string out = v.error + "\n" + scene;
    if (!v.errorFile.empty()) out += "file: " + v.errorFile + "\n";
    if (!v.errorLog.empty()) out += v.errorLog + (v.errorLog.back() == '\n' ? "" : "\n");
    return out;
  }
  std::string out = scene;
  if (!v.diagnosis.reading.empty()) out += "reading: " + v.diagnosis.reading + "\n";
  if (!v.exrFile.empty()) out += "error layers: " + v.exrFile + "\n";
  if (!v.heatPng.empty()) {
    const std::string heat = junitAttachment(reportDir, v.heatPng);
    out += heat.empty() ? "heat map: " + v.heatPng + "\n" : "[[ATTACHMENT|" + heat + "]]\n";
  }
  return out;
}

void testcase(std::ostringstream& x, const ViewResult& v, const Thresholds& t,
              const fs::path& reportDir) {
  x << "    <testcase classname=\"" << escape(v.scene) << "\" name=\""
    << escape(v.variant + "/" + v.camera) << "\" time=\"" << seconds(v.seconds) << "\">\n";
  if (!v.error.empty()) {
    x << "      <error type=\"" << escape(v.errorType) << "\" message=\"" << escape(v.error)
      << "\">"
      << text("the view could not be judged: " + v.error +
              (v.errorLog.empty() ? std::string() : "\n" + v.errorLog))
      << "</error>\n";
  } else if (!v.comparison.pass) {
    x << "      <failure type=\"lighting-mismatch\" message=\"" << escape(summaryLine(v, t))
      << "\">" << text(v.diagnosis.summary) << "</failure>\n";
  }
  const std::string out = systemOut(v, reportDir);
  if (!out.empty()) x << "      <system-out>" << text(out) << "</system-out>\n";
  x << "    </testcase>\n";
}

}  // namespace

std::string junitTimestamp(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  std::array<char, 32> buffer{};
  if (gmtime_r(&seconds, &utc) == nullptr ||
      std::strftime(buffer.data(), buffer.size(), "%Y-%m-%dT%H:%M:%S", &utc) != 19) {
    return "1970-01-01T00:00:00";
  }
  return buffer.data();
}

std::string junitHostname() {
  std::array<char, HOST_NAME_MAX + 1> name{};
  if (gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') return "localhost";
  return name.data();
}

std::string junitAttachment(const fs::path& reportDir, const std::string& file) {
  fs::path path = (reportDir / file).lexically_normal();
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (path.is_absolute() && !ec) {
    const fs::path relative = path.lexically_relative(cwd);
    if (!relative.empty() && *relative.begin() != "..") path = relative;
  }
  const std::string text = path.generic_string();
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '[' || c == ']' || c == '|' || u < 0x20 || u == 0x7f) return "";
  }
  return text;
}

std::string junitXml(const std::vector<ViewResult>& views, const Thresholds& thresholds,
                     const JunitRun& run) {
  int failures = 0, errors = 0;
  double total = 0.0;
  for (const ViewResult& v : views) {
    errors += v.error.empty() ? 0 : 1;
    failures += v.error.empty() && !v.comparison.pass ? 1 : 0;
    total += v.seconds;
  }
  const std::string counts = "\" tests=\"" + std::to_string(views.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors);
  const std::string title = escape(run.title.empty() ? std::string("truelight") : run.title);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"" << title << counts << "\" time=\"" << seconds(total) << "\">\n"
    << "  <testsuite name=\"" << title << counts << "\" skipped=\"0\" time=\"" << seconds(total)
    << "\" timestamp=\"" << junitTimestamp(run.started) << "\" hostname=\""
    << escape(run.hostname.empty() ? junitHostname() : run.hostname)
    << "\" id=\"0\" package=\"truelight\">\n";
  properties(x, thresholds, run.provenance);
  for (const ViewResult& v : views) testcase(x, v, thresholds, run.reportDir);
  x << "    <system-out/>\n    <system-err/>\n  </testsuite>\n</testsuites>\n";
  return x.str();
}

}  // namespace truelight::reports
