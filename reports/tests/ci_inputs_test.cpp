// Suites and thresholds decide what CI trusts: each hostile or mistaken file below is refused
// with the file, the JSON pointer and the problem, and none is read past the size limit.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../fuzz/fuzz_ci_inputs.hpp"
#include "truelight/reports/suite.hpp"
#include "truelight/reports/thresholds.hpp"

namespace truelight::reports {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string text;
  std::string expected;  // a part of the message: the pointer and the problem
};

class CiInputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("truelight-ci-inputs-" + std::to_string(getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "a.json") << "{}";
  }
  void TearDown() override { fs::remove_all(dir_); }

  template <class Load>
  std::string errorOf(const std::string& name, const std::string& text, Load load) {
    std::ofstream(dir_ / name, std::ios::trunc) << text;
    try {
      load(dir_ / name);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

const char* const kSuite = R"("format": "truelight-suite/1")";

std::string suite(const std::string& members) {
  return std::string("{") + kSuite + ", " + members + "}";
}

TEST_F(CiInputsTest, HostileSuitesAreRefusedWithThePointerAndTheProblem) {
  const std::vector<Case> cases = {
      {suite(R"("views": [])"), "/views: expected a non-empty array of views"},
      {std::string("{") + kSuite + "}", "/views: expected a non-empty array"},
      {suite(R"("views": {})"), "/views: expected a non-empty array"},
      {suite(R"("views": [{"scene": "a.json", "camera": ["front"]}])"),
       "/views/0/camera: unknown key \"camera\" (did you mean \"cameras\"?)"},
      {suite(R"("views": [{"scene": "a.json", "variant": ["night"]}])"),
       "/views/0/variant: unknown key \"variant\" (did you mean \"variants\"?)"},
      {suite(R"("views": [{"scene": "a.json"}], "treshold": "t.json")"),
       "/treshold: unknown key \"treshold\" (did you mean \"thresholds\"?)"},
      {suite(R"("views": [{"scene": "a.json", "scene": "b.json"}])"),
       "/views/0/scene: duplicate key \"scene\""},
      {suite(R"("views": [{"scene": "a.json"}], "views": [])"), "/views: duplicate key"},
      {suite(R"("views": [{"scene": "a.json", "variants": []}])"),
       "/views/0/variants: expected a non-empty array of variant names"},
      {suite(R"("views": [{"scene": "a.json", "variants": ["night", "night"]}])"),
       "/views/0/variants/1: \"night\" is listed twice"},
      {suite(R"("views": [{"scene": "a.json", "cameras": [""]}])"),
       "/views/0/cameras/0: expected camera (a non-empty string)"},
      {suite(R"("views": [{"scene": "a.json", "cameras": [3]}])"),
       "/views/0/cameras/0: expected camera"},
      {suite(R"("views": [{"scene": ""}])"), "/views/0/scene: expected a scene file name"},
      {suite(R"("views": [{"scene": "."}])"), "/views/0/scene: no such scene file"},
      {suite(R"("views": [{"scene": "nowhere.json"}])"), "/views/0/scene: no such scene file"},
      {suite(R"("views": ["a.json"])"), "/views/0: expected an object"},
      {suite(R"("views": [{"scene": "a.json"}], "size": "640x0")"),
       "/size: expected WIDTHxHEIGHT, each side from 1 to 16384"},
      {suite(R"("views": [{"scene": "a.json"}], "size": "99999x9")"), "/size: expected"},
      {suite(R"("views": [{"scene": "a.json"}], "size": 640)"), "/size: expected an image size"},
      {suite(R"("views": [{"scene": "a.json"}], "thresholds": "")"), "/thresholds: expected"},
      {R"({"format": "truelight-suite/2", "views": []})",
       "/format: expected \"truelight-suite/1\""},
      {"[]", ": /: expected an object"},
      {"{\"format\": \"truelight-suite/1\",\n \"views\": [", "suite.json:2:"},
      {std::string(200, '[') + std::string(200, ']'), "nested deeper than 64 levels"},
  };
  for (const Case& c : cases) {
    const std::string message = errorOf("suite.json", c.text, loadSuite);
    EXPECT_NE(message.find((dir_ / "suite.json").string()), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << c.text << "\n  gave: " << message << "\n  expected: " << c.expected;
  }
  EXPECT_EQ(
      errorOf("suite.json", suite(R"("views": [{"scene": "a.json", "cameras": []}])"), loadSuite),
      "no error");
}

TEST_F(CiInputsTest, HostileThresholdsAreRefusedWithThePointerAndTheProblem) {
  const auto t = [](const std::string& members) {
    return std::string(R"({"format": "truelight-thresholds/1", )") + members + "}";
  };
  const std::string ok = R"("stableMaxError": 1e-3, "unstableTolerance": 0.05)";
  const std::vector<Case> cases = {
      {t(ok + R"(, "unstableMaxFraction": 2)"),
       "/unstableMaxFraction: expected a number from 0 to 1"},
      {t(ok + R"(, "unstableMaxFraction": -0.1)"), "/unstableMaxFraction: expected"},
      {t(R"("stableMaxError": 1e308, "unstableTolerance": 0.05, "unstableMaxFraction": 0.01)"),
       "/stableMaxError: expected a number greater than 0 and less than 1"},
      {t(R"("stableMaxError": 1, "unstableTolerance": 0.05, "unstableMaxFraction": 0.01)"),
       "/stableMaxError: expected"},
      {t(R"("stableMaxError": 0, "unstableTolerance": 0.05, "unstableMaxFraction": 0.01)"),
       "/stableMaxError: expected"},
      {t(R"("stableMaxError": 1e-3, "unstableTolerance": 7, "unstableMaxFraction": 0.01)"),
       "/unstableTolerance: expected"},
      {t(R"("stableMaxError": "1e-3", "unstableTolerance": 0.05, "unstableMaxFraction": 0.01)"),
       "/stableMaxError: expected a number"},
      {t(ok), "/unstableMaxFraction: required"},
      {t(ok + R"(, "unstableMaxFraction": 0.01, "stableMaxEror": 1e-4)"),
       "/stableMaxEror: unknown key \"stableMaxEror\" (did you mean \"stableMaxError\"?)"},
      {t(ok + R"(, "unstableMaxFraction": 0.01, "stableMaxError": 0.5)"),
       "/stableMaxError: duplicate key"},
      {t(ok + R"(, "unstableMaxFraction": 1e400)"), "thresholds.json:1:"},
      {R"({"format": "truelight-thresholds/0"})", "/format: expected"},
  };
  for (const Case& c : cases) {
    const std::string message = errorOf("thresholds.json", c.text, loadThresholds);
    EXPECT_NE(message.find((dir_ / "thresholds.json").string()), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << c.text << "\n  gave: " << message << "\n  expected: " << c.expected;
  }
  EXPECT_EQ(errorOf("thresholds.json",
                    t(ok + R"(, "unstableMaxFraction": 0, "measured": {"any": [1, "notes"]})"),
                    loadThresholds),
            "no error");
}

TEST_F(CiInputsTest, FilesOverTheLimitOrNotFilesAreRefusedUnread) {
  const std::string big = suite(R"("description": ")" + std::string(5 << 20, 'x') +
                                R"(", "views": [{"scene": "a.json"}])");
  EXPECT_NE(errorOf("suite.json", big, loadSuite).find("over the limit of 4194304 bytes"),
            std::string::npos);
  setenv("TRUELIGHT_MAX_JSON_BYTES", "8M", 1);
  EXPECT_EQ(errorOf("suite.json", big, loadSuite), "no error");
  unsetenv("TRUELIGHT_MAX_JSON_BYTES");
  for (const fs::path& odd : {fs::path("/dev/zero"), dir_}) {
    try {
      loadThresholds(odd);
      ADD_FAILURE() << odd << " was read";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("not a file"), std::string::npos) << e.what();
    }
  }
}

// The fuzz targets' bodies over their seeds and every finding kept in reports/fuzz/corpus/: each
// input is accepted or refused with std::invalid_argument, never anything else.
TEST(CiInputsFuzzCorpus, EveryInputIsAcceptedOrRefusedCleanly) {
  const fs::path root = fs::path(TRUELIGHT_SOURCE_DIR);
  int inputs = 0, accepted = 0;
  const auto each = [&](const fs::path& dir, bool (*parse)(const std::string&)) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(accepted += parse(text) ? 1 : 0);
      ++inputs;
    }
  };
  each(root / "reports/fuzz/corpus/suite", fuzzing::parseSuiteText);
  each(root / "reports/fuzz/corpus/thresholds", fuzzing::parseThresholdsText);
  EXPECT_GE(inputs, 7);
  EXPECT_GE(accepted, 3);
}

}  // namespace
}  // namespace truelight::reports
