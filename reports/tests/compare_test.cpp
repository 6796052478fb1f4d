// The comparison, the statistics, the report files and the suite/threshold loaders on small
// images made here (no renderer).
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "truelight/images/render_layers.hpp"
#include "truelight/reports/compare.hpp"
#include "truelight/reports/diagnosis.hpp"
#include "truelight/reports/report.hpp"
#include "truelight/reports/suite.hpp"
#include "truelight/reports/thresholds.hpp"

namespace truelight::reports {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 8, kH = 6;

// A grey render, every pixel object 0, with the reference's layers (mask all stable).
images::LayeredImage grey(float value, bool reference) {
  images::LayeredImage image = reference ? images::layers::makeReferenceImage(kW, kH, false)
                                         : images::layers::makeRenderImage(kW, kH);
  for (const char* c : {"color.R", "color.G", "color.B"})
    std::fill(image.channel(c).begin(), image.channel(c).end(), value);
  std::fill(image.channel("color.A").begin(), image.channel("color.A").end(), 1.0f);
  std::fill(image.channel("object.id").begin(), image.channel("object.id").end(), 0.0f);
  if (reference) {
    for (const char* layer : {"colorLodMin", "colorLodMax"}) {
      for (const char* c : {".R", ".G", ".B", ".A"}) {
        image.channel(std::string(layer) + c) = image.channel(std::string("color") + c);
      }
    }
  }
  return image;
}

std::size_t at(int x, int y) {
  return static_cast<std::size_t>(y) * kW + x;
}

TEST(Compare, IdenticalImagesPassWithZeroError) {
  const ViewComparison c = compareViews(grey(0.5f, false), grey(0.5f, true), Thresholds{});
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.stable.pixels, kW * kH);
  EXPECT_EQ(c.unstable.pixels, 0);
  EXPECT_EQ(c.stable.max, 0.0);
  EXPECT_EQ(c.stable.psnr, 200.0);
  ASSERT_EQ(c.objects.size(), 1u);
  EXPECT_EQ(c.objects[0].id, 0);
  for (const char* name :
       {"raster.R", "reference.A", "diff.G", "absdiff.B", "relerr.Y", "error.Y", "image.R",
        "mask.Y", "normalAngle.Y", "positionError.Y", "uvError.Y", "objectMismatch.Y"}) {
    EXPECT_TRUE(c.layers.hasChannel(name)) << name;
  }
}

TEST(Compare, OneStablePixelOffFailsAndIsLocated) {
  images::LayeredImage raster = grey(0.5f, false);
  raster.channel("color.G")[at(3, 2)] = 0.51f;
  const ViewComparison c = compareViews(raster, grey(0.5f, true), Thresholds{});
  EXPECT_FALSE(c.pass);
  EXPECT_NEAR(c.stable.max, 0.01, 1e-6);
  EXPECT_EQ(c.stable.maxX, 3);
  EXPECT_EQ(c.stable.maxY, 2);
  EXPECT_FLOAT_EQ(c.stable.maxRaster[1], 0.51f);
  EXPECT_FLOAT_EQ(c.stable.maxReference[1], 0.5f);
  EXPECT_NEAR(c.stable.fractionOver, 1.0 / (kW * kH), 1e-12);
  EXPECT_NEAR(c.layers.channel("diff.G")[at(3, 2)], 0.01f, 1e-6f);
  EXPECT_NEAR(c.stableMargin, 0.1, 1e-4);
}

TEST(Compare, UnstablePixelPassesWhenANeighbourMatches) {
  images::LayeredImage raster = grey(0.5f, false);
  images::LayeredImage reference = grey(0.5f, true);
  // An edge: the reference is white from x = 4 on, the raster from x = 3 (one pixel off).
  for (int y = 0; y < kH; ++y) {
    for (int x = 3; x < kW; ++x) {
      for (const char* c : {"color.R", "color.G", "color.B"}) {
        raster.channel(c)[at(x, y)] = 1.0f;
        if (x >= 4) {
          reference.channel(c)[at(x, y)] = 1.0f;
          for (const char* l : {"colorLodMin.", "colorLodMax."})
            reference.channel(std::string(l) + (c + 6))[at(x, y)] = 1.0f;
        }
      }
    }
    reference.channel("mask.Y")[at(3, y)] = float(images::layers::mask::kEdge);
  }
  const ViewComparison c = compareViews(raster, reference, Thresholds{});
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.unstable.max, 0.0);
  // The same pixel marked stable fails strictly.
  std::fill(reference.channel("mask.Y").begin(), reference.channel("mask.Y").end(), 0.0f);
  const ViewComparison strict = compareViews(raster, reference, Thresholds{});
  EXPECT_FALSE(strict.pass);
  EXPECT_NEAR(strict.stable.max, 0.5, 1e-6);
}

// Next to an object edge (ids 0 | 1 at x = 4) the raster is one pixel off. A reference with a
// mask that calls the pixel stable is believed (strict: fails); an image without a mask gets the
// neighbourhood tolerance at its edges (passes).
TEST(Compare, EdgesAreLooseOnlyWhereTheReferenceHasNoMask) {
  const auto edged = [](images::LayeredImage image, int from) {
    for (int y = 0; y < kH; ++y) {
      for (int x = from; x < kW; ++x) {
        for (const char* c : {"color.R", "color.G", "color.B"}) image.channel(c)[at(x, y)] = 1.0f;
        image.channel("object.id")[at(x, y)] = 1.0f;
      }
    }
    return image;
  };
  const images::LayeredImage raster = edged(grey(0.5f, false), 3);
  const ViewComparison withoutMask = compareViews(raster, edged(grey(0.5f, false), 4), {});
  EXPECT_TRUE(withoutMask.pass);
  EXPECT_EQ(withoutMask.edgeUnstable, 2 * kH);  // columns 3 and 4
  images::LayeredImage reference = edged(grey(0.5f, true), 4);
  for (const char* l : {"colorLodMin", "colorLodMax"}) {
    for (const char* c : {".R", ".G", ".B", ".A"}) {
      reference.channel(std::string(l) + c) = reference.channel(std::string("color") + c);
    }
  }
  const ViewComparison withMask = compareViews(raster, reference, {});
  EXPECT_FALSE(withMask.pass);
  EXPECT_EQ(withMask.edgeUnstable, 0);
  EXPECT_NEAR(withMask.stable.max, 0.5, 1e-6);
}

TEST(Compare, LodRangeAcceptsAnythingBetween) {
  images::LayeredImage reference = grey(0.5f, true);
  for (const char* c : {"colorLodMin.R", "colorLodMin.G", "colorLodMin.B"})
    reference.channel(c)[at(1, 1)] = 0.4f;
  for (const char* c : {"colorLodMax.R", "colorLodMax.G", "colorLodMax.B"})
    reference.channel(c)[at(1, 1)] = 0.6f;
  images::LayeredImage raster = grey(0.5f, false);
  for (const char* c : {"color.R", "color.G", "color.B"}) raster.channel(c)[at(1, 1)] = 0.58f;
  const ViewComparison c = compareViews(raster, reference, Thresholds{});
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.lodRange, 1);
  EXPECT_EQ(c.unstable.pixels, 0);
  EXPECT_EQ(c.error[at(1, 1)], 0.0f);
}

TEST(Compare, LodRangePixelsAreJudgedStrictly) {
  // 0.02 outside the range: within the neighbourhood tolerance (0.05), over the strict 1e-3.
  images::LayeredImage reference = grey(0.5f, true);
  for (const char* c : {"colorLodMin.R", "colorLodMin.G", "colorLodMin.B"})
    reference.channel(c)[at(1, 1)] = 0.4f;
  for (const char* c : {"colorLodMax.R", "colorLodMax.G", "colorLodMax.B"})
    reference.channel(c)[at(1, 1)] = 0.6f;
  images::LayeredImage raster = grey(0.5f, false);
  raster.channel("color.G")[at(1, 1)] = 0.62f;
  const ViewComparison c = compareViews(raster, reference, Thresholds{});
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.unstable.pixels, 0);
  EXPECT_NEAR(c.stable.max, 0.02, 1e-6);
  EXPECT_EQ(c.stable.maxX, 1);
  EXPECT_EQ(c.stable.maxY, 1);
}

TEST(Compare, NonFiniteRasterIsAnError) {
  images::LayeredImage raster = grey(0.5f, false);
  raster.channel("color.R")[at(0, 0)] = std::numeric_limits<float>::quiet_NaN();
  const ViewComparison c = compareViews(raster, grey(0.5f, true), Thresholds{});
  EXPECT_FALSE(c.pass);
  EXPECT_GT(c.stable.max, 1.0);
}

TEST(Compare, DifferentSizesOrMissingChannelsAreRefused) {
  EXPECT_THROW(compareViews(images::LayeredImage(3, 3), grey(0.5f, true), Thresholds{}), BadImages);
  images::LayeredImage noColor(kW, kH);
  noColor.addLayer("color", {"R", "G", "B"});
  EXPECT_THROW(compareViews(noColor, grey(0.5f, true), Thresholds{}), BadImages);
}

// Colours are judged as the course's 8-bit framebuffer stores them: above 1 is 1 on both sides,
// and the error layers keep the unclamped values.
TEST(Compare, ColoursAboveOneAreJudgedAsTheFramebufferStoresThem) {
  const ViewComparison c = compareViews(grey(1.3f, false), grey(1.7f, true), Thresholds{});
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.stable.max, 0.0);
  EXPECT_FLOAT_EQ(c.layers.channel("reference.R")[at(2, 2)], 1.7f);
  EXPECT_NEAR(c.layers.channel("diff.G")[at(2, 2)], -0.4f, 1e-6f);
  // Below 1 a difference is still one.
  const ViewComparison below = compareViews(grey(0.99f, false), grey(1.7f, true), Thresholds{});
  EXPECT_FALSE(below.pass);
  EXPECT_NEAR(below.stable.max, 0.01, 1e-6);
  EXPECT_FLOAT_EQ(below.stable.maxReference[0], 1.7f);
}

// A reference with a reading's layers: a delta moves its colour and interval, bounds widen it.
images::LayeredImage withReading(float delta, float low, float high) {
  images::LayeredImage reference = grey(0.5f, true);
  for (const char* layer : {"delta", "low", "high"}) reference.addLayer(layer, {"R", "G", "B"});
  for (const char* c : {".R", ".G", ".B"}) {
    auto fill = [&](const char* layer, float v) {
      auto& plane = reference.channel(std::string(layer) + c);
      std::fill(plane.begin(), plane.end(), v);
    };
    fill("delta", delta);
    fill("low", low);
    fill("high", high);
  }
  return reference;
}

TEST(Compare, AReadingsDeltaMovesTheColourAndItsBoundsWidenIt) {
  const images::LayeredImage reference = withReading(0.2f, 0.3f, 0.5f);
  const images::LayeredImage raster = grey(0.7f, false);
  EXPECT_FALSE(compareViews(raster, reference, Thresholds{}).pass);
  const ViewComparison moved = compareViews(raster, reference, Thresholds{}, {"delta", "", ""});
  EXPECT_TRUE(moved.pass);
  EXPECT_NEAR(moved.layers.channel("reference.B")[at(1, 1)], 0.7f, 1e-6f);
  EXPECT_FALSE(compareViews(grey(0.5f, false), reference, Thresholds{}, {"delta", "", ""}).pass);
  // Bounds 0.3 .. 0.5 (then moved by 0.2: 0.5 .. 0.7) accept 0.55 only with the delta.
  const images::LayeredImage between = grey(0.55f, false);
  EXPECT_FALSE(compareViews(between, reference, Thresholds{}, {"", "", ""}).pass);
  EXPECT_TRUE(compareViews(between, reference, Thresholds{}, {"delta", "low", "high"}).pass);
  EXPECT_TRUE(compareViews(grey(0.35f, false), reference, Thresholds{}, {"", "low", "high"}).pass);
  EXPECT_THROW(compareViews(raster, reference, Thresholds{}, {"absent", "", ""}), BadImages);
}

// passes is compareViews(...).pass, on stable and unstable pixels, over and under each threshold.
TEST(Compare, PassesAgreesWithCompareViews) {
  const images::LayeredImage reference = withReading(0.1f, 0.45f, 0.5f);
  for (float value : {0.3f, 0.45f, 0.5f, 0.5005f, 0.502f, 0.6f, 0.6005f, 0.61f, 1.5f}) {
    for (int unstableColumns : {0, 1, 3}) {
      images::LayeredImage ref = reference;
      for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < unstableColumns; ++x) {
          ref.channel("mask.Y")[at(x, y)] = float(images::layers::mask::kEdge);
        }
      }
      images::LayeredImage raster = grey(0.5f, false);
      for (const char* c : {"color.R", "color.G", "color.B"}) raster.channel(c)[at(0, 2)] = value;
      for (const ReadingView& view :
           {ReadingView{}, ReadingView{"delta", "", ""}, ReadingView{"delta", "low", "high"}}) {
        EXPECT_EQ(passes(raster, ref, Thresholds{}, view),
                  compareViews(raster, ref, Thresholds{}, view).pass)
            << value << " " << unstableColumns << " " << view.delta << view.boundsMin;
      }
    }
  }
}

TEST(Diagnosis, VoteCountsThePixelsWhereTheReadingsDiffer) {
  images::LayeredImage reference = withReading(0.0f, 0.0f, 0.0f);
  reference.addLayer("other", {"R", "G", "B"});
  images::LayeredImage raster = grey(0.5f, false);
  // Four pixels where the other reading is 0.2 brighter: the raster follows it on two, the frame
  // on one, neither on the fourth (0.6).
  for (int x : {1, 2, 3, 4}) {
    for (const char* c : {"R", "G", "B"})
      reference.channel(std::string("other.") + c)[at(x, 0)] = 0.2f;
  }
  for (int x : {1, 2}) {
    for (const char* c : {"color.R", "color.G", "color.B"}) raster.channel(c)[at(x, 0)] = 0.7f;
  }
  for (const char* c : {"color.R", "color.G", "color.B"}) raster.channel(c)[at(4, 0)] = 0.6f;
  ReadingVote vote = voteReading(raster, reference, {}, "other", 1e-3);
  EXPECT_EQ(vote.alternative, 2);
  EXPECT_EQ(vote.frame, 1);
  // Where the two are the same once clamped (both above 1), nothing tells.
  for (const char* c : {"color.R", "color.G", "color.B"}) {
    auto& plane = reference.channel(c);
    std::fill(plane.begin(), plane.end(), 1.5f);
  }
  vote = voteReading(grey(1.5f, false), reference, {}, "other", 1e-3);
  EXPECT_EQ(vote.alternative + vote.frame, 0);
}

TEST(Heat, BlackAtZeroRedNearOneWhiteAbove) {
  EXPECT_EQ(heatColor(0.0f), (std::array<float, 3>{0, 0, 0}));
  EXPECT_EQ(heatColor(2.0f), (std::array<float, 3>{1, 1, 1}));
  const auto small = heatColor(1e-6f), large = heatColor(0.99f);
  EXPECT_GT(small[2], 0.9f);
  EXPECT_GT(large[0], 0.9f);
}

TEST(Diagnosis, RanksTheHypothesisThatExplainsTheRaster) {
  const images::LayeredImage reference = grey(0.5f, true);
  const images::LayeredImage raster = grey(0.7f, false);
  const ViewComparison c = compareViews(raster, reference, Thresholds{});
  const auto render = [](const std::string& h) {
    return grey(h == "no-attenuation" ? 0.7f : 0.3f, true);
  };
  const Diagnosis d =
      diagnose(raster, reference, c, {"no-cel", "no-attenuation", "gouraud"}, render, Thresholds{});
  ASSERT_TRUE(d.explained);
  EXPECT_EQ(d.ranked.front().name, "no-attenuation");
  EXPECT_EQ(d.ranked.front().residual, 0.0);
  EXPECT_NE(d.summary.find("E11"), std::string::npos);
}

TEST(Diagnosis, SaysPlainlyWhenNothingExplains) {
  const images::LayeredImage reference = grey(0.5f, true);
  const images::LayeredImage raster = grey(0.9f, false);
  const ViewComparison c = compareViews(raster, reference, Thresholds{});
  const auto render = [](const std::string&) { return grey(0.55f, true); };
  const Diagnosis d = diagnose(raster, reference, c, {"no-cel", "gouraud"}, render, Thresholds{});
  EXPECT_FALSE(d.explained);
  EXPECT_NE(d.summary.find("no known mistake explains"), std::string::npos);
  EXPECT_FALSE(d.worstPixels.empty());
}

fs::path tempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("truelight-reports-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(Report, WritesJsonJunitHtmlAndViewFiles) {
  const fs::path dir = tempDir("report");
  prepareOutputDir(dir);
  ViewResult v;
  v.scene = "plane";
  v.variant = "default";
  v.camera = "main";
  v.name = "plane-default-main";
  images::LayeredImage raster = grey(0.5f, false);
  raster.channel("color.R")[0] = 0.9f;
  v.comparison = compareViews(raster, grey(0.5f, true), Thresholds{});
  v.objectNames = {"floor"};
  writeViewFiles(dir, v);
  writeReport(dir, {v}, Thresholds{}, "test <report>");
  for (const char* f : {"report.json", "junit.xml", "index.html", "plane-default-main.exr",
                        "plane-default-main-heat.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  std::ifstream in(dir / "report.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema"], "truelight-report/3");
  EXPECT_FALSE(j["pass"].get<bool>());
  EXPECT_EQ(j["views"][0]["objects"][0]["name"], "floor");
  EXPECT_EQ(j["views"][0]["stable"]["maxPixel"][0], 0);
  std::ifstream html(dir / "index.html");
  const std::string page((std::istreambuf_iterator<char>(html)), {});
  EXPECT_NE(page.find("test &lt;report&gt;"), std::string::npos);
  EXPECT_EQ(page.find("http"), std::string::npos) << "the page must not reach the network";
  const images::LayeredImage back = images::readImage(dir / "plane-default-main.exr");
  EXPECT_FLOAT_EQ(back.channel("diff.R")[0], 0.4f);
  fs::remove_all(dir);
}

TEST(Report, UnwritableFolderIsRefused) {
  EXPECT_THROW(prepareOutputDir("/proc/truelight-cannot-be-here"), images::ImageIoError);
}

TEST(Suite, TheProjectSuiteAndThresholdsLoad) {
  const Suite suite = loadSuite(defaultSuiteFile());
  EXPECT_GE(suite.entries.size(), 9u);
  const Thresholds t = loadThresholds(suite.thresholds);
  EXPECT_DOUBLE_EQ(t.stableMaxError, 1e-3);
}

TEST(Suite, AMissingSceneIsNamed) {
  const fs::path dir = tempDir("suite");
  fs::create_directories(dir);
  std::ofstream(dir / "suite.json")
      << R"({"format": "truelight-suite/1", "views": [{"scene": "nowhere.json"}]})";
  try {
    loadSuite(dir / "suite.json");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/views/0/scene"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "t.json") << R"({"format": "truelight-thresholds/1", "stableMaxError": -1})";
  EXPECT_THROW(loadThresholds(dir / "t.json"), std::invalid_argument);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace truelight::reports
