// Reading a finished sweep for the check/gate report (--sweep DIR) and copying it in.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "truelight/sweeps/report_section.hpp"

namespace truelight::sweeps {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class SweepDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("truelight-sweepdir-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    results_ = {{"format", "truelight-sweep/1"},
                {"config", "tiny.json"},
                {"started", "2026-12-12T17:00:00Z"},
                {"complete", true},
                {"gl", "llvmpipe"},
                {"charts", json::array({json{{"name", "a"}}, json{{"name", "b"}}})},
                {"points", json::array({json::object(), json::object(), json::object()})}};
    charts_ = {{"format", "truelight-sweep-charts/1"}, {"points", 3}, {"charts", json::array()}};
    for (const char* name : {"a", "b"}) {
      charts_["charts"].push_back(
          {{"name", name},
           {"kind", std::string(name) == "a" ? "speed-accuracy" : "stability"},
           {"title", std::string("Chart ") + name},
           {"sentence", std::string("Chart ") + name + " shows it."},
           {"png", std::string(name) + ".png"},
           {"svg", std::string(name) + ".svg"}});
      std::ofstream(dir_ / (std::string(name) + ".png"), std::ios::binary) << "\x89PNG\r\n\x1a\nxx";
      std::ofstream(dir_ / (std::string(name) + ".svg")) << "<?xml?><svg></svg>";
    }
    write();
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write() {
    std::ofstream(dir_ / "results.json") << results_.dump();
    std::ofstream(dir_ / "charts.json") << charts_.dump();
  }
  std::string error() {
    try {
      readSweepSection(dir_);
    } catch (const SweepDirError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
  json results_, charts_;
};

TEST_F(SweepDir, ReadsTheChartsAndTheirSentences) {
  const reports::SweepSection section = readSweepSection(dir_);
  ASSERT_EQ(section.charts.size(), 2u);
  EXPECT_EQ(section.charts[0].kind, "speed-accuracy");
  EXPECT_EQ(section.charts[1].sentence, "Chart b shows it.");
  EXPECT_EQ(section.charts[1].png, "b.png");
  EXPECT_NE(section.summary.find("2 charts, 3 points"), std::string::npos) << section.summary;
  EXPECT_EQ(section.summary.find("INCOMPLETE"), std::string::npos);
}

TEST_F(SweepDir, SaysWhenTheSweepWasInterrupted) {
  results_["complete"] = false;
  write();
  EXPECT_NE(readSweepSection(dir_).summary.find("INCOMPLETE"), std::string::npos);
}

TEST_F(SweepDir, RefusesAFolderWithoutASweep) {
  EXPECT_THROW(readSweepSection(dir_ / "none"), SweepDirError);
  fs::remove(dir_ / "results.json");
  EXPECT_NE(error().find("results.json: cannot read"), std::string::npos) << error();
}

TEST_F(SweepDir, RefusesMissingOrStaleCharts) {
  fs::remove(dir_ / "charts.json");
  EXPECT_NE(error().find("charts.json: cannot read"), std::string::npos) << error();
  charts_["points"] = 2;  // results.json has gained a point since the charts were drawn
  write();
  EXPECT_NE(error().find("does not describe"), std::string::npos) << error();
  charts_["points"] = 3;
  write();
  fs::remove(dir_ / "b.png");
  EXPECT_NE(error().find("b.png: missing or empty chart"), std::string::npos) << error();
  std::ofstream(dir_ / "b.png") << "<html>";
  EXPECT_NE(error().find("b.png: not a chart image"), std::string::npos) << error();
  charts_["charts"][1]["png"] = "../b.png";
  write();
  EXPECT_NE(error().find("not a file name in the folder"), std::string::npos) << error();
  results_["format"] = "x";
  write();
  EXPECT_NE(error().find("results.json: /format: expected"), std::string::npos) << error();
}

TEST_F(SweepDir, CopiesEveryFileIntoTheReport) {
  const fs::path report = dir_ / "report";
  const reports::SweepSection copied =
      copySweepSection(readSweepSection(dir_), dir_, report, "sweep");
  EXPECT_EQ(copied.results, "sweep/results.json");
  ASSERT_EQ(copied.charts.size(), 2u);
  EXPECT_EQ(copied.charts[1].png, "sweep/b.png");
  EXPECT_EQ(copied.charts[1].svg, "sweep/b.svg");
  for (const char* f : {"results.json", "a.png", "a.svg", "b.png", "b.svg"}) {
    EXPECT_EQ(fs::file_size(report / "sweep" / f), fs::file_size(dir_ / f)) << f;
  }
  for (const auto& entry : fs::directory_iterator(report / "sweep")) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

}  // namespace
}  // namespace truelight::sweeps
