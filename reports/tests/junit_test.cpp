// junit.xml's writer against the project's schema (reports/junit/junit.xsd), with the real
// validator (xmllint, Debian's libxml2-utils): a passing, a failing and an errored view, names
// that are markup or control characters, and documents the schema must refuse.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "truelight/reports/junit.hpp"

namespace truelight::reports {
namespace {

namespace fs = std::filesystem;

const fs::path kSchema = fs::path(TRUELIGHT_SOURCE_DIR) / "reports/junit/junit.xsd";

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// The command's output (stdout and stderr) and its exit status.
std::pair<int, std::string> run(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool haveXmllint() {
  return run("command -v xmllint").first == 0;
}

class JunitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(haveXmllint())
        << "xmllint is missing: install Debian's libxml2-utils (scripts/install-deps.sh)";
    dir_ = fs::temp_directory_path() /
           ("truelight-junit-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

  // xmllint's verdict on `text` against the schema: 0 valid; its messages in `log`.
  int validate(const std::string& text, std::string* log = nullptr) {
    const fs::path file = write("doc.xml", text);
    const auto [code, out] =
        run("xmllint --noout --schema " + quoted(kSchema) + " " + quoted(file));
    if (log != nullptr) *log = out;
    return code;
  }

  std::string xpath(const std::string& text, const std::string& expression) {
    const fs::path file = write("query.xml", text);
    std::string out = run("xmllint --xpath \"" + expression + "\" " + quoted(file)).second;
    if (!out.empty() && out.back() == '\n') out.pop_back();  // xmllint ends the result with one
    return out;
  }

  fs::path dir_;
};

ViewResult judged(const std::string& scene, const std::string& camera, bool pass) {
  ViewResult v;
  v.scene = scene;
  v.variant = "default";
  v.camera = camera;
  v.name = viewStem(v.scene, v.variant, v.camera);
  v.seconds = pass ? 1.25 : 2e-5;  // a tiny time must not be written as 2e-05
  v.comparison.pass = pass;
  v.comparison.stable.max = pass ? 1e-5 : 0.2;
  v.comparison.stableMargin = pass ? 100.0 : 0.005;
  v.comparison.unstableMargin = pass ? 100.0 : 0.5;
  v.diagnosis.reading = "the statement's reading";
  v.diagnosis.summary = pass ? "passes" : "the lights are not attenuated (E3 attenuation)";
  v.exrFile = v.name + ".exr";
  v.heatPng = v.name + "-heat.png";
  return v;
}

ViewResult errored() {
  ViewResult v;
  v.scene = "spot_falloff";
  v.variant = "default";
  v.camera = "above";
  v.name = viewStem(v.scene, v.variant, v.camera);
  v.error = "the shaders did not finish in 2 s";
  v.diagnosis.summary = v.error;
  v.heatPng = v.name + "-heat.png";
  return v;
}

JunitRun runAt(const fs::path& reportDir) {
  // 2023-11-14T22:13:20 UTC.
  return {"truelight gate suite.json",
          std::chrono::system_clock::from_time_t(1700000000),
          "ci-runner",
          reportDir,
          {}};
}

std::string threeViews() {
  return junitXml(
      {judged("cel_bands", "front", true), judged("street", "corner", false), errored()},
      Thresholds{}, runAt("out"));
}

TEST_F(JunitTest, PassFailureAndErrorAreValidAndCounted) {
  const std::string xml = threeViews();
  std::string log;
  ASSERT_EQ(validate(xml, &log), 0) << log << xml;
  EXPECT_EQ(xpath(xml, "string(/testsuites/testsuite/@tests)"), "3");
  EXPECT_EQ(xpath(xml, "string(/testsuites/testsuite/@failures)"), "1");
  EXPECT_EQ(xpath(xml, "string(/testsuites/testsuite/@errors)"), "1");
  EXPECT_EQ(xpath(xml, "string(/testsuites/@errors)"), "1");
  EXPECT_EQ(xpath(xml, "string(/testsuites/testsuite/@timestamp)"), "2023-11-14T22:13:20");
  EXPECT_EQ(xpath(xml, "string(/testsuites/testsuite/@hostname)"), "ci-runner");
  EXPECT_EQ(xpath(xml, "count(//testcase)"), "3");
  EXPECT_EQ(xpath(xml, "count(//testcase[@classname='cel_bands']/*[self::failure or self::error])"),
            "0");
  const std::string failure = "//testcase[@classname='street']/failure";
  EXPECT_EQ(xpath(xml, "string(" + failure + "/@type)"), "lighting-mismatch");
  EXPECT_NE(xpath(xml, "string(" + failure + ")").find("E3 attenuation"), std::string::npos);
  EXPECT_NE(xpath(xml, "string(" + failure + "/@message)").find("FAIL street/default/corner"),
            std::string::npos);
  EXPECT_EQ(xpath(xml, "string(//testcase[@classname='street']/@time)"), "0.000");
  const std::string error = "//testcase[@classname='spot_falloff']/error";
  EXPECT_EQ(xpath(xml, "string(" + error + "/@type)"), "render-failed");
  EXPECT_EQ(xpath(xml, "string(" + error + "/@message)"), "the shaders did not finish in 2 s");
  EXPECT_EQ(xpath(xml, "string(//property[@name='thresholds.stableMaxError']/@value)"), "0.001");
  EXPECT_EQ(xpath(xml, "string(//property[@name='truelight.version']/@value)"), TRUELIGHT_VERSION);
}

TEST_F(JunitTest, ShaderCompileErrorCarriesTheLogAndProvenance) {
  ViewResult v = errored();
  v.error = "mine/phong.fs.glsl: does not compile";
  v.errorType = "shader-compile";
  v.errorFile = "mine/phong.fs.glsl";
  v.errorLog = "mine/phong.fs.glsl:37: error: syntax error, unexpected '<', expecting ';'";
  v.provenance.set("scene.sha256", "ab12");
  JunitRun r = runAt(dir_);
  r.provenance.set("truelight.version", "not written twice");
  r.provenance.set("thresholds.stableMaxError", "not written twice");
  r.provenance.set("gl.renderer", "llvmpipe <&> \"quoted\"");
  const std::string xml = junitXml({v}, Thresholds{}, r);
  std::string log;
  ASSERT_EQ(validate(xml, &log), 0) << log << xml;
  EXPECT_EQ(xpath(xml, "string(//error/@type)"), "shader-compile");
  EXPECT_NE(xpath(xml, "string(//error)").find("phong.fs.glsl:37: error"), std::string::npos);
  const std::string out = xpath(xml, "string(//testcase/system-out)");
  EXPECT_NE(out.find("file: mine/phong.fs.glsl"), std::string::npos) << out;
  EXPECT_NE(out.find("expecting ';'"), std::string::npos) << out;
  EXPECT_NE(out.find("scene.sha256: ab12"), std::string::npos) << out;
  EXPECT_EQ(xpath(xml, "string(//property[@name='gl.renderer']/@value)"),
            "llvmpipe <&> \"quoted\"");
  EXPECT_EQ(xpath(xml, "count(//property[@name='truelight.version'])"), "1");
  EXPECT_EQ(xpath(xml, "count(//property[@name='thresholds.stableMaxError'])"), "1");
}

TEST_F(JunitTest, HeatMapAttachedInGitLabsForm) {
  const std::string xml = threeViews();
  const std::string out = xpath(xml, "string(//testcase[@classname='street']/system-out)");
  EXPECT_NE(out.find("\n[[ATTACHMENT|out/street-default-corner-heat.png]]\n"), std::string::npos)
      << out;
  // On a line of its own in the file too, for readers that match lines of the raw text.
  EXPECT_NE(xml.find("\n[[ATTACHMENT|out/street-default-corner-heat.png]]\n"), std::string::npos)
      << xml;
  EXPECT_NE(xpath(xml, "string(//testcase[@classname='cel_bands']/system-out)").find("ATTACHMENT"),
            std::string::npos);
  // A view that could not be judged has no heat map worth showing.
  EXPECT_EQ(xpath(xml, "string(//testcase[@classname='spot_falloff']/system-out)").find("ATTACH"),
            std::string::npos);
}

TEST_F(JunitTest, HostileNamesStayValid) {
  ViewResult v = judged("a\x01<b>&\"c\"]]>\xff\xfe", "cam\x1b[31m\n|]]", false);
  v.variant = "'var'\t\r";
  v.diagnosis.summary = "</failure><failure type=\"x\">";
  std::string log;
  const std::string xml = junitXml({v}, Thresholds{}, runAt("out[1]|x"));
  ASSERT_EQ(validate(xml, &log), 0) << log << xml;
  EXPECT_EQ(xpath(xml, "count(//failure)"), "1");
  // A folder name that would end the attachment line early: no attachment, the file named.
  EXPECT_EQ(xml.find("[[ATTACHMENT"), std::string::npos) << xml;
  EXPECT_NE(xml.find("heat map: "), std::string::npos) << xml;
}

TEST_F(JunitTest, NoViewsIsValid) {
  std::string log;
  const std::string xml = junitXml({}, Thresholds{}, runAt("out"));
  EXPECT_EQ(validate(xml, &log), 0) << log << xml;
}

TEST_F(JunitTest, SchemaRefusesWhatImportersRequire) {
  const std::string valid = threeViews();
  ASSERT_EQ(validate(valid), 0);
  struct Mutation {
    const char* what;
    std::regex pattern;
    const char* replacement;
  };
  const std::vector<Mutation> mutations = {
      {"testsuite without errors", std::regex("(<testsuite [^>]*?) errors=\"[0-9]+\""), "$1"},
      {"testsuite without timestamp", std::regex(" timestamp=\"[^\"]*\""), ""},
      {"timestamp with a timezone", std::regex("(timestamp=\"[^\"]*)\""), "$1Z\""},
      {"testsuite without hostname", std::regex(" hostname=\"[^\"]*\""), ""},
      {"time with an exponent", std::regex("time=\"0\\.000\""), "time=\"2e-05\""},
      {"testcase without classname", std::regex(" classname=\"street\""), ""},
      {"failure without type", std::regex(" type=\"lighting-mismatch\""), ""},
      {"error without message", std::regex("(<error type=\"[^\"]*\") message=\"[^\"]*\""), "$1"},
      {"no properties", std::regex("<properties>[\\s\\S]*</properties>\n"), ""},
      {"negative count", std::regex("failures=\"1\""), "failures=\"-1\""},
      {"a testsuites attribute Jenkins refuses", std::regex("<testsuites "),
       "<testsuites skipped=\"0\" "},
  };
  for (const Mutation& m : mutations) {
    const std::string changed = std::regex_replace(valid, m.pattern, m.replacement,
                                                   std::regex_constants::format_first_only);
    ASSERT_NE(changed, valid) << m.what << ": the mutation did not apply";
    std::string log;
    EXPECT_NE(validate(changed, &log), 0) << m.what << ": accepted\n" << changed;
  }
}

TEST(JunitFormat, TimestampIsUtcWithoutZone) {
  EXPECT_EQ(junitTimestamp(std::chrono::system_clock::from_time_t(0)), "1970-01-01T00:00:00");
  EXPECT_EQ(junitTimestamp(std::chrono::system_clock::from_time_t(1700000000)),
            "2023-11-14T22:13:20");
}

TEST(JunitFormat, AttachmentRelativeToTheWorkingDirectory) {
  EXPECT_EQ(junitAttachment("truelight-gate", "a-heat.png"), "truelight-gate/a-heat.png");
  EXPECT_EQ(junitAttachment("./x/../gate", "a-heat.png"), "gate/a-heat.png");
  EXPECT_EQ(junitAttachment(fs::current_path() / "gate", "a-heat.png"), "gate/a-heat.png");
  const fs::path outside = fs::current_path().root_path() / "elsewhere-truelight";
  if (fs::current_path() != fs::current_path().root_path()) {
    EXPECT_EQ(junitAttachment(outside, "a-heat.png"), "/elsewhere-truelight/a-heat.png");
  }
  EXPECT_EQ(junitAttachment("gate]]", "a-heat.png"), "");
  EXPECT_EQ(junitAttachment("ga\nte", "a-heat.png"), "");
}

}  // namespace
}  // namespace truelight::reports
