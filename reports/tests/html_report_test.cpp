// index.html in headless Chromium (Debian's /usr/bin/chromium): the page opens from disk, shows
// every view with its images, table and diagnosis, and renders to a non-blank screenshot; with a
// sweep, its "Speed and accuracy / Stability" section shows every chart, each image loaded.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "truelight/images/render_layers.hpp"
#include "truelight/reports/compare.hpp"
#include "truelight/reports/report.hpp"

namespace truelight::reports {
namespace {

namespace fs = std::filesystem;

constexpr const char* kChromium = "/usr/bin/chromium";

// A 64x48 render with a gradient, so that previews and the screenshot have content.
images::LayeredImage gradient(bool reference, float shift) {
  images::LayeredImage image = reference ? images::layers::makeReferenceImage(64, 48, false)
                                         : images::layers::makeRenderImage(64, 48);
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * 64 + x;
      image.channel("color.R")[i] = x / 63.0f;
      image.channel("color.G")[i] = y / 47.0f + (x > 40 ? shift : 0.0f);
      image.channel("color.B")[i] = 0.3f;
      image.channel("color.A")[i] = 1.0f;
    }
  }
  return image;
}

std::string chromium(const fs::path& profile, const std::string& args) {
  return std::string(kChromium) +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync "
         "--user-data-dir=" +
         profile.string() + " " + args + " 2>/dev/null";
}

TEST(HtmlReport, OpensFromDiskInHeadlessChromium) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is absent (apt-get install chromium)";
  const fs::path dir = fs::temp_directory_path() / ("truelight-html-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  prepareOutputDir(dir / "report");
  std::vector<ViewResult> views(2);
  for (int k = 0; k < 2; ++k) {
    ViewResult& v = views[k];
    v.scene = "plane";
    v.variant = "default";
    v.camera = k == 0 ? "front" : "side";
    v.name = "plane-default-" + v.camera;
    v.objectNames = {"floor"};
    images::LayeredImage raster = gradient(false, k == 0 ? 0.0f : 0.2f);
    images::LayeredImage reference = gradient(true, 0.0f);
    if (k == 1) {
      // The floor covers a few pixels that are all unstable (an edge): it has no stable pixel.
      for (const int i : {5, 6, 7, 69, 70, 71}) {
        raster.channel("object.id")[i] = reference.channel("object.id")[i] = 0.0f;
        reference.channel("mask.Y")[i] = static_cast<float>(images::layers::mask::kEdge);
      }
    }
    v.comparison = compareViews(raster, reference, Thresholds{});
    if (k == 1)
      v.diagnosis = {true,
                     0.1,
                     {{"no-attenuation", "E11 spot", 0.0}},
                     true,
                     "Phong",
                     "Phong; one-sided lighting",
                     "most likely no-attenuation",
                     {}};
    writeViewFiles(dir / "report", v);
  }
  writeReport(dir / "report", views, Thresholds{}, "html test");

  const fs::path page = dir / "report" / "index.html";
  const fs::path dom = dir / "dom.html", shot = dir / "shot.png";
  ASSERT_EQ(std::system(
                (chromium(dir / "p1", "--dump-dom file://" + page.string()) + " > " + dom.string())
                    .c_str()),
            0);
  std::ifstream in(dom);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("1 of 2 views pass"), std::string::npos) << s.substr(0, 500);
  EXPECT_NE(s.find("PASS plane / default / front"), std::string::npos);
  EXPECT_NE(s.find("FAIL plane / default / side"), std::string::npos);
  EXPECT_NE(s.find("most likely no-attenuation"), std::string::npos);
  EXPECT_NE(s.find("plane-default-side-heat.png"), std::string::npos);
  EXPECT_NE(s.find("<td>sky</td>"), std::string::npos);  // object.id -1 nearly everywhere
  // The summary lists the failure first, linked to its section; the pass is folded after it.
  const std::size_t triage = s.find("<nav id=\"triage\">");
  ASSERT_NE(triage, std::string::npos) << s.substr(0, 2000);
  const std::size_t failing =
      s.find("<a href=\"#plane-default-side\">FAIL plane / default / side</a>", triage);
  const std::size_t passing =
      s.find("<a href=\"#plane-default-front\">PASS plane / default / front", triage);
  EXPECT_NE(failing, std::string::npos) << s.substr(triage, 1500);
  EXPECT_NE(passing, std::string::npos) << s.substr(triage, 1500);
  EXPECT_LT(failing, passing);
  EXPECT_NE(s.find("most likely no-attenuation", triage), std::string::npos);
  // The sections in the same order: the failing view's before the passing one's, which is folded.
  EXPECT_LT(s.find("id=\"plane-default-side\""), s.find("id=\"plane-default-front\""));
  EXPECT_LT(s.find("<details id=\"passing\">"), s.find("id=\"plane-default-front\""));
  // One wording for figures against their limits, and no stand-in numbers.
  EXPECT_NE(s.find("x over the limit 1.000e-03"), std::string::npos);
  EXPECT_NE(s.find("0, under the limit"), std::string::npos);  // the pass: no error at all
  EXPECT_EQ(s.find("1.000e+09"), std::string::npos);
  EXPECT_EQ(s.find("1.000e+30"), std::string::npos);
  EXPECT_EQ(s.find("(margin "), std::string::npos);
  // An object with no stable pixel says so, where a PSNR of 0.0 read as the worst score.
  EXPECT_NE(s.find("no stable pixels"), std::string::npos);
  EXPECT_NE(s.find(">exact<"), std::string::npos);  // the passing view's exact match

  ASSERT_EQ(std::system(chromium(dir / "p2", "--screenshot=" + shot.string() +
                                                 " --window-size=1280,900 file://" + page.string())
                            .c_str()),
            0);
  const images::LayeredImage png = images::readImage(shot);
  EXPECT_EQ(png.width(), 1280);
  EXPECT_EQ(png.height(), 900);
  // Non-blank: the page background is near-white; the previews and headings are not.
  const auto& g =
      png.channel(png.channelNames().size() >= 3 ? png.channelNames()[1] : png.channelNames()[0]);
  long long dark = 0;
  for (const float v : g) dark += v < 0.5f ? 1 : 0;
  EXPECT_GT(dark, 2000) << "the screenshot looks blank";
  fs::remove_all(dir);
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(HtmlReport, ShowsTheSweepsChartsWithImagesThatLoad) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is absent (apt-get install chromium)";
  const fs::path dir =
      fs::temp_directory_path() / ("truelight-html-sweep-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path report = dir / "report";
  prepareOutputDir(report / "sweep");
  std::vector<ViewResult> views(1);
  views[0].scene = "plane";
  views[0].variant = "default";
  views[0].camera = "front";
  views[0].name = "plane-default-front";
  views[0].comparison = compareViews(gradient(false, 0.0f), gradient(true, 0.0f), Thresholds{});
  writeViewFiles(report, views[0]);

  // Two charts as the sweep copies them in (PNG and SVG under sweep/), and one whose PNG is
  // missing: the page must show it, and the check below must see that it does not load.
  SweepSection sweep;
  sweep.summary = "3 charts, 12 points";
  sweep.results = "sweep/results.json";
  std::ofstream(report / "sweep" / "results.json") << "{}";
  for (const char* name : {"speed-a", "stability-b", "stability-missing"}) {
    SweepChart c;
    c.name = name;
    c.kind = std::string(name).rfind("speed", 0) == 0 ? "speed-accuracy" : "stability";
    c.title = std::string("Chart ") + name;
    c.sentence = std::string("What ") + name + " shows: gl phong passes at every value.";
    c.png = "sweep/" + c.name + ".png";
    c.svg = "sweep/" + c.name + ".svg";
    if (c.name != "stability-missing") {
      images::writePngPreview(report / c.png, gradient(false, 0.0f), "color");
      std::ofstream(report / c.svg) << "<svg xmlns=\"http://www.w3.org/2000/svg\"/>";
    }
    sweep.charts.push_back(c);
  }
  writeReport(report, views, Thresholds{}, "html sweep test", sweep);
  const std::string page = readText(report / "index.html");
  EXPECT_NE(page.find("Speed and accuracy / Stability"), std::string::npos);
  EXPECT_LT(page.find("<h3>Speed and accuracy</h3>"), page.find("<h3>Stability</h3>"));

  // A copy of the page that records, once loaded, whether each chart image decoded.
  const std::string probe =
      "<script>window.addEventListener('load', () => { document.body.setAttribute('data-charts', "
      "[...document.querySelectorAll('#sweep img')].map(i => (i.complete && i.naturalWidth > 0 ? "
      "'loaded:' : 'broken:') + i.getAttribute('src')).join(' ')); });</script></body>";
  std::string probed = page;
  probed.replace(probed.rfind("</body>"), 7, probe);
  std::ofstream(report / "probe.html") << probed;
  const fs::path dom = dir / "dom.html";
  ASSERT_EQ(std::system((chromium(dir / "p1", "--virtual-time-budget=5000 --dump-dom file://" +
                                                  (report / "probe.html").string()) +
                         " > " + dom.string())
                            .c_str()),
            0);
  const std::string s = readText(dom);
  EXPECT_NE(s.find("<h2>Speed and accuracy / Stability</h2>"), std::string::npos)
      << s.substr(0, 500);
  EXPECT_NE(s.find("What stability-b shows: gl phong passes at every value."), std::string::npos);
  EXPECT_NE(s.find("loaded:sweep/speed-a.png"), std::string::npos) << s.substr(s.find("<body"));
  EXPECT_NE(s.find("loaded:sweep/stability-b.png"), std::string::npos);
  EXPECT_NE(s.find("broken:sweep/stability-missing.png"), std::string::npos);
  EXPECT_NE(s.find("href=\"sweep/stability-b.svg\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(HtmlReport, HasNoSweepSectionWithoutASweep) {
  const fs::path dir =
      fs::temp_directory_path() / ("truelight-html-nosweep-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  prepareOutputDir(dir);
  writeReport(dir, {}, Thresholds{}, "no sweep");
  const std::string page = readText(dir / "index.html");
  EXPECT_EQ(page.find("id=\"sweep\""), std::string::npos);
  EXPECT_EQ(page.find("Speed and accuracy"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace truelight::reports
