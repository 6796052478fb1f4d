#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../fuzz/fuzz_sweep_config.hpp"
#include "truelight/sweeps/config.hpp"

namespace truelight::sweeps {
namespace {

const char* const kMinimal = R"({
  "format": "truelight-sweep-config/1",
  "charts": [{
    "name": "shininess", "kind": "stability", "scene": "../scenes/a.json",
    "patch": {"meshes": {"floor": {"subdivisions": [4, 4]}}},
    "parameter": {"name": "shininess", "values": [1, 10, 2.5], "log": true,
                  "patch": {"materials": {"m": {"shininess": "$value"}}}},
    "methods": [{"name": "phong", "renderer": "gl"},
                {"name": "rt", "renderer": "rt", "spp": 2, "shaders": "x"}]
  }]
})";

TEST(SweepConfig, ReadsChartsParametersAndMethods) {
  const SweepConfig config = parseConfig(kMinimal, "/cfg/sweep.json");
  ASSERT_EQ(config.charts.size(), 1u);
  const Chart& chart = config.charts[0];
  EXPECT_EQ(chart.kind, ChartKind::Stability);
  EXPECT_EQ(chart.scene, std::filesystem::path("/scenes/a.json"));
  EXPECT_EQ(chart.referenceSamplesPerAxis, 8);
  EXPECT_EQ(chart.patch["meshes"]["floor"]["subdivisions"][0], 4);
  EXPECT_EQ(chart.parameter.values.size(), 3u);
  EXPECT_TRUE(chart.parameter.log);
  ASSERT_EQ(chart.methods.size(), 2u);
  EXPECT_EQ(chart.methods[1].samplesPerAxis, 2);
  EXPECT_EQ(chart.methods[1].shaders, std::filesystem::path("/cfg/x"));
}

TEST(SweepConfig, SubstitutesTheValueAsAnIntegerWhereItIsOne) {
  const SweepConfig config = parseConfig(kMinimal, "/cfg/sweep.json");
  const Parameter& p = config.charts[0].parameter;
  const nlohmann::json ten = patchFor(p, 1, 10.0);
  EXPECT_TRUE(ten["materials"]["m"]["shininess"].is_number_integer());
  EXPECT_EQ(ten["materials"]["m"]["shininess"].get<int>(), 10);
  EXPECT_DOUBLE_EQ(patchFor(p, 2, 2.5)["materials"]["m"]["shininess"].get<double>(), 2.5);
}

TEST(SweepConfig, PatchesMergeInOrder) {
  const nlohmann::json doc = {{"a", {{"b", 1}, {"c", 2}}}, {"d", 3}};
  const nlohmann::json patched = applyPatches(
      doc, {nlohmann::json{{"a", {{"b", 5}}}}, nullptr, nlohmann::json{{"d", nullptr}}});
  EXPECT_EQ(patched, (nlohmann::json{{"a", {{"b", 5}, {"c", 2}}}}));
}

TEST(SweepConfig, ErrorsNameTheFileAndThePointer) {
  const auto message = [](const std::string& text) {
    try {
      parseConfig(text, "sweep.json");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"format": "x", "charts": []})"),
            "sweep.json: /format: expected \"truelight-sweep-config/1\"");
  std::string bad = kMinimal;
  bad.replace(bad.find("\"gl\""), 4, "\"vk\"");
  EXPECT_EQ(message(bad), "sweep.json: /charts/0/methods/0/renderer: expected \"gl\" or \"rt\"");
  bad = kMinimal;
  bad.replace(bad.find("\"log\""), 5, "\"lg\"");
  EXPECT_EQ(message(bad),
            "sweep.json: /charts/0/parameter/lg: unknown key \"lg\" (did you mean \"log\"?); "
            "allowed: name, unit, values, log, size, patch, patches, referenceAt");
  EXPECT_NE(message("{").find("sweep.json:1:1: /: "), std::string::npos) << message("{");
}

TEST(SweepConfig, JudgesWithTheGatesThresholds) {
  std::string text = kMinimal;
  text.replace(text.find("\"patch\": {\"meshes\""), 0, "\"metric\": \"gate\", ");
  const SweepConfig config = parseConfig(text, "/cfg/sweep.json");
  EXPECT_EQ(config.charts[0].metric, "gate");
  // By default the project's tests/suite/thresholds.json, as the gate reads it.
  EXPECT_EQ(config.thresholdsFile.filename(), "thresholds.json");
  EXPECT_EQ(config.thresholdsFile.parent_path().filename(), "suite");
  EXPECT_GT(config.thresholds.stableMaxError, 0.0);
  EXPECT_GT(config.thresholds.unstableMaxFraction, 0.0);

  const auto message = [](const std::string& bad) {
    try {
      parseConfig(bad, "sweep.json");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string both = text;
  both.replace(both.find("\"metric\""), 0, "\"threshold\": 0.1, ");
  EXPECT_EQ(message(both),
            "sweep.json: /charts/0/threshold: the gate metric uses the configuration's thresholds "
            "file");
  std::string wrong = kMinimal;
  wrong.replace(wrong.find("\"patch\": {\"meshes\""), 0, "\"metric\": \"max\", ");
  EXPECT_EQ(message(wrong), "sweep.json: /charts/0/metric: expected \"p99\", \"rms\" or \"gate\"");
  std::string missing = kMinimal;
  missing.replace(missing.find("\"charts\""), 0, "\"thresholds\": \"nope.json\", ");
  EXPECT_NE(message(missing).find("sweep.json: /thresholds: nope.json: cannot read"),
            std::string::npos)
      << message(missing);
}

TEST(SweepConfig, TheProjectsConfigurationsLoad) {
  for (const char* name : {"default.json", "tiny.json"}) {
    const SweepConfig config =
        loadConfig(std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "sweeps/configs" / name);
    EXPECT_FALSE(config.charts.empty()) << name;
    for (const Chart& chart : config.charts) {
      EXPECT_TRUE(std::filesystem::exists(chart.scene)) << name << ": " << chart.scene;
      EXPECT_FALSE(chart.sentence.empty()) << name << ": " << chart.name;
      for (const Method& m : chart.methods) {
        if (!m.shaders.empty()) {
          EXPECT_TRUE(std::filesystem::is_directory(m.shaders)) << m.name;
        }
      }
    }
  }
}

// The fuzz target's body over its seeds and every finding kept in sweeps/fuzz/corpus/, and the
// project's configurations: each is accepted or refused with a ConfigError, never anything else.
TEST(SweepConfigFuzzCorpus, EveryInputIsAcceptedOrRefusedCleanly) {
  const std::filesystem::path root = TRUELIGHT_SOURCE_DIR;
  int inputs = 0, accepted = 0;
  for (const char* dir : {"sweeps/fuzz/corpus", "sweeps/configs"}) {
    for (const auto& entry : std::filesystem::directory_iterator(root / dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(accepted += fuzzing::parseSweepConfigText(text) ? 1 : 0);
      ++inputs;
    }
  }
  EXPECT_GE(inputs, 4);
  EXPECT_GE(accepted, 4);
}

}  // namespace
}  // namespace truelight::sweeps
