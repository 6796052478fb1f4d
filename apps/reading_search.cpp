#include "reading_search.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "truelight/reports/diagnosis.hpp"
#include "truelight/rt_reference/readings.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::apps {

namespace {

// A family's frame is shaded under its default linear reading (0): another is its delta layer.
constexpr int kFrameLinear = 0;

reports::ReadingView viewOf(int linear) {
  reports::ReadingView view;
  if (linear != kFrameLinear) view.delta = rt::linearReadingLayer(linear);
  view.boundsMin = rt::kReadingMinLayer;
  view.boundsMax = rt::kReadingMaxLayer;
  return view;
}

// Whether linear readings a and b draw anything differently in this view (by more than 1e-4).
bool linearReadingsDiffer(const images::LayeredImage& image, int a, int b) {
  for (const char* c : {".R", ".G", ".B"}) {
    const auto plane = [&](int k) -> const float* {
      return k == kFrameLinear ? nullptr : image.channel(rt::linearReadingLayer(k) + c).data();
    };
    const float *pa = plane(a), *pb = plane(b);
    const std::size_t n = static_cast<std::size_t>(image.width()) * image.height();
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs((pa ? pa[i] : 0.0f) - (pb ? pb[i] : 0.0f)) > 1e-4f) return true;
    }
  }
  return false;
}

// One axis of the linear readings: the value found, and whether another value of it would draw
// this view differently.
std::string linearAxis(const images::LayeredImage& image, int found, bool spotAmbient) {
  const rt::LinearReading r = rt::linearReading(found);
  bool toldApart = false;
  const int values = spotAmbient ? rt::kSpotAmbientReadings : rt::kTextureTintReadings;
  for (int v = 0; v < values && !toldApart; ++v) {
    rt::LinearReading other = r;
    (spotAmbient ? other.spotAmbient : other.textureTint) = v;
    const int k = rt::linearReadingIndex(other);
    toldApart = k != found && linearReadingsDiffer(image, k, found);
  }
  const std::string name =
      spotAmbient ? rt::spotAmbientName(r.spotAmbient) : rt::textureTintName(r.textureTint);
  return toldApart ? name : name + " (not told apart here)";
}

// A local reading as the raster follows it, from the pixels where it changes the colour.
std::string localAxis(const images::LayeredImage& raster, const ReadingSearch& s,
                      rt::LocalReading reading, double tolerance) {
  const reports::ReadingVote vote =
      reports::voteReading(raster, s.reference, s.view, rt::localReadingLayer(reading), tolerance);
  if (vote.frame + vote.alternative == 0) {
    return rt::localReadingName(reading, false) + " (not told apart here)";
  }
  const bool on = vote.alternative > vote.frame;
  return rt::localReadingName(reading, on) + " (" +
         std::to_string(on ? vote.alternative : vote.frame) + " of " +
         std::to_string(vote.frame + vote.alternative) + " px that tell)";
}

std::string describe(const images::LayeredImage& raster, const ReadingSearch& s, int linear,
                     double tolerance) {
  std::string out = rt::specularModelName(s.settings.specularModel) + "; " +
                    rt::celTermsName(s.settings.celTerms) + "; " +
                    linearAxis(s.reference, linear, true) + "; " +
                    linearAxis(s.reference, linear, false);
  for (int k = 0; k < rt::kLocalReadingCount; ++k) {
    out += "; " + localAxis(raster, s, static_cast<rt::LocalReading>(k), tolerance);
  }
  return out;
}

}  // namespace

images::LayeredImage renderReferenceUnder(const RenderRequest& request,
                                          const rt::ReferenceSettings& settings) {
  try {
    return rt::renderReference(request.scene, request.camera, request.width, request.height,
                               settings);
  } catch (const std::invalid_argument& e) {
    // A bad setting, size or camera, or a scene state the reference does not model: input.
    throw BadInput(std::string("rt: ") + e.what());
  }
}

// How far the raster follows `other` rather than `frame` where they differ: the pixels that vote
// for it less those that vote against (voteBetween; > 0: it does). A raster with a mistake votes
// only where one of the two explains it, so a reading that merely makes up for part of the
// mistake (as fitting by the mean error would pick) gains nothing.
long long preference(const reports::ReadingVote& vote) {
  return vote.alternative - vote.frame;
}

ReadingSearch searchReadings(const images::LayeredImage& raster, const ReferenceSource& render,
                             const reports::Thresholds& thresholds) {
  const double tolerance = thresholds.stableMaxError;
  ReadingSearch first, nearest;
  bool haveFirst = false;
  long long nearestPreference = 0;
  for (const rt::ReadingFamily& family : rt::readingFamilies()) {
    ReadingSearch s;
    s.settings.specularModel = family.specularModel;
    s.settings.celTerms = family.celTerms;
    s.settings.readingLayers = true;
    s.specularModel = rt::specularModelName(family.specularModel);
    s.reference = render(s.settings);
    s.view = viewOf(kFrameLinear);
    for (int k = 0; k < rt::kLinearReadingCount; ++k) {
      if (!reports::passes(raster, s.reference, thresholds, viewOf(k))) continue;
      s.matched = true;
      s.view = viewOf(k);
      s.settings.spotAmbient = rt::linearReading(k).spotAmbient;
      s.settings.textureTint = rt::linearReading(k).textureTint;
      s.description = describe(raster, s, k, tolerance);
      return s;
    }
    if (!haveFirst) {
      first = std::move(s);
      haveFirst = true;
      continue;
    }
    const long long p = preference(
        reports::voteBetween(raster, first.reference, first.view, s.reference, s.view, tolerance));
    if (p > nearestPreference) {
      nearestPreference = p;
      nearest = std::move(s);
    }
  }
  // None matches: the reading the hypotheses are rendered under. The reference's default, but
  // for each axis the value the raster follows where the values differ.
  if (nearestPreference == 0) nearest = std::move(first);
  int linear = kFrameLinear;
  long long linearPreference = 0;
  for (int k = 0; k < rt::kLinearReadingCount; ++k) {
    if (k == kFrameLinear) continue;
    const long long p = preference(reports::voteBetween(raster, nearest.reference, nearest.view,
                                                        nearest.reference, viewOf(k), tolerance));
    if (p > linearPreference) {
      linearPreference = p;
      linear = k;
    }
  }
  nearest.view = viewOf(linear);
  nearest.settings.spotAmbient = rt::linearReading(linear).spotAmbient;
  nearest.settings.textureTint = rt::linearReading(linear).textureTint;
  const auto follows = [&](rt::LocalReading reading) {
    return preference(reports::voteReading(raster, nearest.reference, nearest.view,
                                           rt::localReadingLayer(reading), tolerance)) > 0;
  };
  nearest.settings.twoSided = follows(rt::LocalReading::TwoSided);
  nearest.settings.specularGate = follows(rt::LocalReading::SpecularGate) ? 1 : 0;
  nearest.settings.clampTerms =
      follows(rt::LocalReading::ClampedTerms) ? shading::CLAMP_EACH_LIGHT : shading::CLAMP_NONE;
  nearest.description = "none matches; nearest " + describe(raster, nearest, linear, tolerance);
  return nearest;
}

}  // namespace truelight::apps
