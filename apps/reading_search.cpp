#include "reading_search.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "truelight/rt_reference/readings.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::apps {

namespace {

namespace sh = shading;

int linearOf(const rt::ReferenceSettings& s) {
  return rt::linearReadingIndex({s.spotAmbient, s.textureTint});
}

// Linear reading `linear` on a reference whose frame is shaded under linear reading `own`: its
// delta layer (none for the frame's own, whose delta is 0), and the local readings' bounds.
reports::ReadingView viewOf(int linear, int own) {
  reports::ReadingView view;
  if (linear != own) view.delta = rt::linearReadingLayer(linear);
  view.boundsMin = rt::kReadingMinLayer;
  view.boundsMax = rt::kReadingMaxLayer;
  return view;
}

// Whether linear readings a and b draw anything differently in this view (by more than 1e-4).
bool linearReadingsDiffer(const images::LayeredImage& image, int a, int b, int own) {
  for (const char* c : {".R", ".G", ".B"}) {
    const auto plane = [&](int k) -> const float* {
      return k == own ? nullptr : image.channel(rt::linearReadingLayer(k) + c).data();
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
std::string linearAxis(const images::LayeredImage& image, int found, int own, bool spotAmbient) {
  const rt::LinearReading r = rt::linearReading(found);
  bool toldApart = false;
  const int values = spotAmbient ? rt::kSpotAmbientReadings : rt::kTextureTintReadings;
  for (int v = 0; v < values && !toldApart; ++v) {
    rt::LinearReading other = r;
    (spotAmbient ? other.spotAmbient : other.textureTint) = v;
    const int k = rt::linearReadingIndex(other);
    toldApart = k != found && linearReadingsDiffer(image, k, found, own);
  }
  const std::string name =
      spotAmbient ? rt::spotAmbientName(r.spotAmbient) : rt::textureTintName(r.textureTint);
  return toldApart ? name : name + " (not told apart here)";
}

// Whether a frame rendered under `frame` has the local reading on: its layer then holds the
// colour with it off (fragment_readings.cpp: the other value of each).
bool frameHas(const rt::ReferenceSettings& frame, rt::LocalReading reading) {
  switch (reading) {
    case rt::LocalReading::TwoSided:
      return frame.twoSided;
    case rt::LocalReading::SpecularGate:
      return frame.specularGate == sh::SPECULAR_GATE_OWN;
    case rt::LocalReading::ClampedTerms:
      return frame.clampTerms != sh::CLAMP_NONE;
    case rt::LocalReading::ClampedBlend:
      return false;
  }
  return false;
}

// How far the raster follows `other` rather than `frame` where they differ: the pixels that vote
// for it less those that vote against (voteBetween; > 0: it does). A raster with a mistake votes
// only where one of the two explains it, so a reading that merely makes up for part of the
// mistake (as fitting by the mean error would pick) gains nothing.
long long preference(const reports::ReadingVote& vote) {
  return vote.alternative - vote.frame;
}

// A local reading as the raster follows it, from the pixels where it changes the colour.
std::string localAxis(const images::LayeredImage& raster, const ReadingSearch& s,
                      rt::LocalReading reading, double tolerance) {
  const reports::ReadingVote vote =
      reports::voteReading(raster, s.reference, s.view, rt::localReadingLayer(reading), tolerance);
  const bool own = frameHas(s.frame, reading);
  if (vote.frame + vote.alternative == 0) {
    return rt::localReadingName(reading, own) + " (not told apart here)";
  }
  const bool alternative = vote.alternative > vote.frame;
  return rt::localReadingName(reading, own != alternative) + " (" +
         std::to_string(alternative ? vote.alternative : vote.frame) + " of " +
         std::to_string(vote.frame + vote.alternative) + " px that tell)";
}

std::string describe(const images::LayeredImage& raster, const ReadingSearch& s, int linear,
                     double tolerance) {
  const int own = linearOf(s.frame);
  std::string out = rt::specularModelName(s.settings.specularModel) + "; " +
                    rt::celTermsName(s.settings.celTerms) + "; " +
                    linearAxis(s.reference, linear, own, true) + "; " +
                    linearAxis(s.reference, linear, own, false);
  for (int k = 0; k < rt::kLocalReadingCount; ++k) {
    out += "; " + localAxis(raster, s, static_cast<rt::LocalReading>(k), tolerance);
  }
  return out;
}

// The reference rendered under `settings`, its readings layers on, judged under its own linear
// reading.
ReadingSearch frameUnder(const rt::ReferenceSettings& settings, const ReferenceSource& render) {
  ReadingSearch s;
  s.settings = settings;
  s.settings.readingLayers = true;
  s.frame = s.settings;
  s.specularModel = rt::specularModelName(settings.specularModel);
  s.reference = render(s.frame);
  s.view = viewOf(linearOf(s.frame), linearOf(s.frame));
  return s;
}

// Whether the raster passes s's reference under some linear reading (the frame's own first);
// s then holds it.
bool matchLinear(const images::LayeredImage& raster, const reports::Thresholds& thresholds,
                 ReadingSearch& s) {
  const int own = linearOf(s.frame);
  for (int i = 0; i < rt::kLinearReadingCount; ++i) {
    const int k = (own + i) % rt::kLinearReadingCount;
    if (!reports::passes(raster, s.reference, thresholds, viewOf(k, own))) continue;
    s.matched = true;
    s.view = viewOf(k, own);
    s.settings.spotAmbient = rt::linearReading(k).spotAmbient;
    s.settings.textureTint = rt::linearReading(k).textureTint;
    s.description = describe(raster, s, k, thresholds.stableMaxError);
    return true;
  }
  return false;
}

// s.settings becomes the reading the raster follows on s's reference: for each axis of the linear
// and local readings, the value it follows where the values differ, else the frame's.
void followReadings(const images::LayeredImage& raster, double tolerance, ReadingSearch& s) {
  const int own = linearOf(s.frame);
  int linear = own;
  long long linearPreference = 0;
  for (int k = 0; k < rt::kLinearReadingCount; ++k) {
    if (k == own) continue;
    const long long p = preference(
        reports::voteBetween(raster, s.reference, s.view, s.reference, viewOf(k, own), tolerance));
    if (p > linearPreference) {
      linearPreference = p;
      linear = k;
    }
  }
  s.view = viewOf(linear, own);
  s.settings.spotAmbient = rt::linearReading(linear).spotAmbient;
  s.settings.textureTint = rt::linearReading(linear).textureTint;
  const auto other = [&](rt::LocalReading reading) {
    return preference(reports::voteReading(raster, s.reference, s.view,
                                           rt::localReadingLayer(reading), tolerance)) > 0;
  };
  const rt::ReferenceSettings& f = s.frame;
  if (other(rt::LocalReading::TwoSided)) s.settings.twoSided = !f.twoSided;
  if (other(rt::LocalReading::SpecularGate)) {
    s.settings.specularGate =
        f.specularGate == sh::SPECULAR_GATE_OWN ? sh::SPECULAR_GATE_LAMBERT : sh::SPECULAR_GATE_OWN;
  }
  if (other(rt::LocalReading::ClampedTerms)) {
    s.settings.clampTerms = f.clampTerms == sh::CLAMP_NONE ? sh::CLAMP_EACH_LIGHT : sh::CLAMP_NONE;
  }
}

bool sameReading(const rt::ReferenceSettings& a, const rt::ReferenceSettings& b) {
  return a.specularModel == b.specularModel && a.celTerms == b.celTerms &&
         a.spotAmbient == b.spotAmbient && a.textureTint == b.textureTint &&
         a.twoSided == b.twoSided && a.specularGate == b.specularGate &&
         a.clampTerms == b.clampTerms;
}

// None matches on s's family: s under the reading the raster follows there, rendered under it
// itself where that is not s's frame, and judged again. A delta moves the colour at the nominal
// texel only; a reading that scales the texel (the spot ambient, the tint, a clamp) scales its
// LOD range too, which only a frame under that reading bounds.
void underNearest(const images::LayeredImage& raster, const ReferenceSource& render,
                  const reports::Thresholds& thresholds, ReadingSearch& s) {
  const double tolerance = thresholds.stableMaxError;
  followReadings(raster, tolerance, s);
  if (!sameReading(s.settings, s.frame)) {
    s = frameUnder(s.settings, render);
    if (matchLinear(raster, thresholds, s)) return;
  }
  s.description = "none matches; nearest " + describe(raster, s, linearOf(s.settings), tolerance);
}

double mean(const std::vector<float>& v) {
  double sum = 0.0;
  for (const float x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

reports::HypothesisRenderer hypothesesUnder(const ReferenceSource& render,
                                            const rt::ReferenceSettings& reading) {
  return [&render, reading](const std::string& hypothesis) {
    rt::ReferenceSettings rt = reading;
    rt.readingLayers = false;
    rt.hypothesis = rt::parseHypothesis(hypothesis);
    return render(rt);
  };
}

// The hypotheses of the best candidates, a pair's each, at most `count`: a single that changes
// nothing in this view ranks above one that fits part of it under the wrong family and spoils the
// rest, and the pair of the latter with another ranks first.
std::vector<std::string> bestHypotheses(const reports::Diagnosis& d,
                                        const std::vector<std::string>& hypotheses,
                                        std::size_t count) {
  std::vector<std::string> best;
  for (const reports::Candidate& c : d.ranked) {
    std::size_t from = 0;
    while (best.size() < count && from <= c.name.size()) {
      const std::size_t plus = std::min(c.name.find('+', from), c.name.size());
      const std::string name = c.name.substr(from, plus - from);
      from = plus + 1;
      const bool known = std::find(hypotheses.begin(), hypotheses.end(), name) != hypotheses.end();
      if (known && std::find(best.begin(), best.end(), name) == best.end()) best.push_back(name);
    }
  }
  return best;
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

ReadingSearch searchReadings(const images::LayeredImage& raster, const ReferenceSource& render,
                             const reports::Thresholds& thresholds) {
  ReadingSearch first, nearest;
  bool haveFirst = false;
  long long nearestPreference = 0;
  for (const rt::ReadingFamily& family : rt::readingFamilies()) {
    rt::ReferenceSettings settings;
    settings.specularModel = family.specularModel;
    settings.celTerms = family.celTerms;
    ReadingSearch s = frameUnder(settings, render);
    if (matchLinear(raster, thresholds, s)) return s;
    if (!haveFirst) {
      first = std::move(s);
      haveFirst = true;
      continue;
    }
    const long long p = preference(reports::voteBetween(
        raster, first.reference, first.view, s.reference, s.view, thresholds.stableMaxError));
    if (p > nearestPreference) {
      nearestPreference = p;
      nearest = std::move(s);
    }
  }
  // None matches: the reading the hypotheses are rendered under. The reference's default, but
  // for each axis the value the raster follows where the values differ.
  if (nearestPreference == 0) nearest = std::move(first);
  underNearest(raster, render, thresholds, nearest);
  return nearest;
}

reports::Diagnosis diagnoseUnderReadings(const images::LayeredImage& raster,
                                         const ReferenceSource& render,
                                         const reports::Thresholds& thresholds,
                                         const std::vector<std::string>& hypotheses,
                                         ReadingSearch& search,
                                         reports::ViewComparison& comparison) {
  reports::Diagnosis d = reports::diagnose(raster, search.reference, comparison, hypotheses,
                                           hypothesesUnder(render, search.settings), thresholds);
  if (d.explained) return d;
  // A mistake can make another family look nearer (a highlight it takes away looks like the
  // default's banded one): the two best hypotheses under the other families, to find one where
  // either explains the raster as the diagnosis counts it (under a quarter of the correct
  // residual).
  const std::vector<std::string> best = bestHypotheses(d, hypotheses, 2);
  double bestResidual = 0.25 * d.baseResidual;
  std::optional<rt::ReferenceSettings> found;
  for (const rt::ReadingFamily& family : rt::readingFamilies()) {
    // The gate's default too: a mistake in the highlights (observer-world) sways its vote.
    rt::ReferenceSettings reading = search.settings;
    reading.specularModel = family.specularModel;
    reading.celTerms = family.celTerms;
    reading.specularGate = sh::SPECULAR_GATE_LAMBERT;
    if (sameReading(reading, search.settings)) continue;
    for (const std::string& h : best) {
      const double residual =
          mean(reports::neighbourhoodError(raster, hypothesesUnder(render, reading)(h)));
      if (residual < bestResidual) {
        bestResidual = residual;
        found = reading;
      }
    }
  }
  if (!found) return d;
  ReadingSearch other = frameUnder(*found, render);
  if (matchLinear(raster, thresholds, other)) {
    // Under its local readings the raster passes there after all: the view passes.
    comparison = reports::compareViews(raster, other.reference, thresholds, other.view);
    search = std::move(other);
    return {};
  }
  const int own = linearOf(other.frame);
  other.description =
      "none matches; nearest " + describe(raster, other, own, thresholds.stableMaxError);
  reports::ViewComparison c =
      reports::compareViews(raster, other.reference, thresholds, other.view);
  reports::Diagnosis again = reports::diagnose(raster, other.reference, c, hypotheses,
                                               hypothesesUnder(render, other.settings), thresholds);
  if (!again.explained) return d;
  search = std::move(other);
  comparison = std::move(c);
  return again;
}

}  // namespace truelight::apps
