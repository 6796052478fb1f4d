#include "truelight/reports/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "truelight/images/render_layers.hpp"

namespace truelight::reports {

namespace {

double mean(const std::vector<float>& e) {
  if (e.empty()) return 0.0;
  double s = 0.0;
  for (const float v : e) s += v;
  return s / static_cast<double>(e.size());
}

// The mean error outside a region: how well the correct reference explains the image once the
// region's pixels are forgiven.
double meanOutside(const std::vector<float>& e, const std::vector<char>& region) {
  double s = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) s += region[i] ? 0.0 : e[i];
  return e.empty() ? 0.0 : s / static_cast<double>(e.size());
}

std::string sci(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::scientific << v;
  return s.str();
}

bool isBlack(const images::LayeredImage& image, std::size_t i) {
  for (const char* c : {"color.R", "color.G", "color.B"}) {
    if (std::abs(image.channel(c)[i]) > 1e-6f) return false;
  }
  return true;
}

// Region causes that no hypothesis of the reference models: glass order (E5) and outlines
// (E6-E9). Each is a candidate when most failing pixels lie in its region.
void addRegionCauses(const images::LayeredImage& raster, const images::LayeredImage& reference,
                     const ViewComparison& comparison, const std::vector<float>& base,
                     std::vector<Candidate>& out) {
  const std::size_t n = comparison.error.size();
  const std::string maskName = std::string(images::layers::kMask) + ".Y";
  if (!reference.hasChannel(maskName)) return;
  const auto& mask = reference.channel(maskName);
  std::vector<char> glass(n, 0), outline(n, 0);
  long long failing = 0, inGlass = 0, inOutline = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned bits = static_cast<unsigned>(mask[i]);
    glass[i] = (bits & images::layers::mask::kGlass) != 0;
    outline[i] =
        (bits & images::layers::mask::kOutline) != 0 || isBlack(raster, i) != isBlack(reference, i);
    if (base[i] <= 1e-3f) continue;
    ++failing;
    inGlass += glass[i];
    inOutline += outline[i];
  }
  if (failing == 0) return;
  if (inGlass >= 0.9 * failing)
    out.push_back({"glass-order", "E5 glass order", meanOutside(base, glass)});
  if (inOutline >= 0.9 * failing) {
    out.push_back({"outline", "E6-E9 outline (stencil)", meanOutside(base, outline)});
  }
}

}  // namespace

std::string criterionOf(const std::string& h) {
  static const std::map<std::string, std::string> kCriteria{
      {"observer-world", "E12 view space"},
      {"no-normal-matrix", "E12 view space (normal matrix)"},
      {"normalized-per-vertex", "E13 normalization after rasterization"},
      {"gouraud", "E10 Phong (per fragment)"},
      {"no-spot-cutoff", "E11 spot"},
      {"opening-angle-radians", "E11 spot (angle unit)"},
      {"spot-direction-world", "E12 view space (spot direction)"},
      {"lights-ignore-parent", "E16 lights follow their model"},
      {"no-attenuation", "E11 spot (distance attenuation)"},
      {"no-cel", "E10 Phong (cel bands)"},
      {"stale-material", "E14 material / E17 per-object uniforms"},
      {"stale-texture", "E15 diffuse texture / E17 per-object uniforms"},
      {"no-texture", "E15 diffuse texture"},
      {"blinn", "none: Blinn is a valid specular model"},
  };
  if (const auto it = kCriteria.find(h); it != kCriteria.end()) return it->second;
  if (h.rfind("cel-levels-", 0) == 0) return "E10 Phong (number of cel bands)";
  return "unknown";
}

namespace {

// The vote over every pixel where colours(i, c, frame, other) gives the two candidates' channel c.
template <class Colours>
ReadingVote vote(const images::LayeredImage& raster, double tolerance, const Colours& colours) {
  ReadingVote out;
  const std::size_t n = static_cast<std::size_t>(raster.width()) * raster.height();
  const char* rgb[3] = {"R", "G", "B"};
  const float* r[3];
  for (int k = 0; k < 3; ++k) r[k] = raster.channel(std::string("color.") + rgb[k]).data();
  const auto stored = [](double v) { return std::clamp(v, 0.0, 1.0); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(r[0][i] + r[1][i] + r[2][i])) continue;
    double gap = 0.0, toFrame = 0.0, toOther = 0.0;
    for (int k = 0; k < 3; ++k) {
      double frame = 0.0, other = 0.0;
      colours(i, k, frame, other);
      const double own = stored(frame), alternative = stored(other), seen = stored(r[k][i]);
      gap = std::max(gap, std::abs(alternative - own));
      toFrame = std::max(toFrame, std::abs(seen - own));
      toOther = std::max(toOther, std::abs(seen - alternative));
    }
    if (!(gap > tolerance) || std::min(toFrame, toOther) > 0.25 * tolerance) continue;
    (toFrame <= toOther ? out.frame : out.alternative) += 1;
  }
  return out;
}

// An image's colour under a view's delta, channel by channel.
struct ColourUnder {
  const float* color[3];
  const float* delta[3];
  ColourUnder(const images::LayeredImage& image, const std::string& deltaLayer) {
    const char* rgb[3] = {"R", "G", "B"};
    for (int k = 0; k < 3; ++k) {
      color[k] = image.channel(std::string("color.") + rgb[k]).data();
      delta[k] = deltaLayer.empty() ? nullptr : image.channel(deltaLayer + "." + rgb[k]).data();
    }
  }
  double at(std::size_t i, int k) const { return color[k][i] + (delta[k] ? delta[k][i] : 0.0f); }
};

}  // namespace

ReadingVote voteReading(const images::LayeredImage& raster, const images::LayeredImage& reference,
                        const ReadingView& view, const std::string& alternative, double tolerance) {
  const ColourUnder frame(reference, view.delta), added(reference, alternative);
  return vote(raster, tolerance, [&](std::size_t i, int k, double& own, double& other) {
    own = frame.at(i, k);
    other = own + added.delta[k][i];
  });
}

ReadingVote voteBetween(const images::LayeredImage& raster, const images::LayeredImage& frame,
                        const ReadingView& frameView, const images::LayeredImage& other,
                        const ReadingView& otherView, double tolerance) {
  const ColourUnder a(frame, frameView.delta), b(other, otherView.delta);
  return vote(raster, tolerance, [&](std::size_t i, int k, double& own, double& alternative) {
    own = a.at(i, k);
    alternative = b.at(i, k);
  });
}

std::string specularModelOf(const images::LayeredImage& raster, const images::LayeredImage& phong,
                            const images::LayeredImage& blinn) {
  long long nearPhong = 0, nearBlinn = 0;
  const std::size_t n = static_cast<std::size_t>(raster.width()) * raster.height();
  for (std::size_t i = 0; i < n; ++i) {
    double dp = 0.0, db = 0.0, gap = 0.0;
    for (const char* c : {"color.R", "color.G", "color.B"}) {
      const double r = raster.channel(c)[i], p = phong.channel(c)[i], b = blinn.channel(c)[i];
      gap = std::max(gap, std::abs(p - b));
      dp += std::abs(r - p);
      db += std::abs(r - b);
    }
    // Only where the two differ, and where one of them explains the raster (another mistake
    // elsewhere must not vote).
    if (gap <= 0.01 || std::min(dp, db) > 0.01) continue;
    (dp < db ? nearPhong : nearBlinn) += 1;
  }
  if (nearPhong + nearBlinn == 0) return "undetermined";
  return nearPhong >= nearBlinn ? "Phong" : "Blinn";
}

Diagnosis diagnose(const images::LayeredImage& raster, const images::LayeredImage& reference,
                   const ViewComparison& comparison, const std::vector<std::string>& hypotheses,
                   const HypothesisRenderer& render, const Thresholds& thresholds) {
  Diagnosis d;
  d.ran = true;
  const std::vector<float> base = neighbourhoodError(raster, reference);
  d.baseResidual = mean(base);
  std::vector<std::pair<Candidate, std::vector<float>>> singles;
  std::vector<std::string> passing;
  for (const std::string& h : hypotheses) {
    const images::LayeredImage image = render(h);
    if (h == "blinn") d.specularModel = specularModelOf(raster, reference, image);
    std::vector<float> e = neighbourhoodError(raster, image);
    // A hypothesis whose render the raster passes against explains it, however small the
    // difference it makes in this view.
    if (compareViews(raster, image, thresholds).pass) passing.push_back(h);
    singles.push_back({{h, criterionOf(h), mean(e)}, std::move(e)});
  }
  std::sort(singles.begin(), singles.end(),
            [](const auto& a, const auto& b) { return a.first.residual < b.first.residual; });
  for (const auto& s : singles) d.ranked.push_back(s.first);
  addRegionCauses(raster, reference, comparison, base, d.ranked);
  const auto explains = [&](const Candidate& c) {
    return c.residual < 0.25 * d.baseResidual ||
           std::find(passing.begin(), passing.end(), c.name) != passing.end();
  };
  const auto byResidual = [](const Candidate& a, const Candidate& b) {
    return a.residual < b.residual;
  };
  std::stable_sort(d.ranked.begin(), d.ranked.end(), byResidual);
  if (d.ranked.empty() || !explains(d.ranked.front())) {
    // Pairs of the four best singles: per pixel the nearer of the two.
    const std::size_t top = std::min<std::size_t>(4, singles.size());
    for (std::size_t a = 0; a < top; ++a) {
      for (std::size_t b = a + 1; b < top; ++b) {
        const auto& ea = singles[a].second;
        const auto& eb = singles[b].second;
        double s = 0.0;
        for (std::size_t i = 0; i < ea.size(); ++i) s += std::min(ea[i], eb[i]);
        d.ranked.push_back({singles[a].first.name + "+" + singles[b].first.name,
                            singles[a].first.criterion + "; " + singles[b].first.criterion,
                            s / std::max<std::size_t>(1, ea.size())});
      }
    }
    std::stable_sort(d.ranked.begin(), d.ranked.end(), byResidual);
  }
  if (d.specularModel.empty()) d.specularModel = "undetermined";
  d.explained = !d.ranked.empty() && explains(d.ranked.front());

  std::vector<std::size_t> order(comparison.error.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t worst = std::min<std::size_t>(5, order.size());
  std::partial_sort(
      order.begin(), order.begin() + worst, order.end(),
      [&](std::size_t a, std::size_t b) { return comparison.error[a] > comparison.error[b]; });
  for (std::size_t i = 0; i < worst; ++i) {
    d.worstPixels.push_back({static_cast<int>(order[i] % comparison.width),
                             static_cast<int>(order[i] / comparison.width)});
  }

  std::ostringstream s;
  if (d.explained) {
    const Candidate& best = d.ranked.front();
    s << "most likely " << best.name << " (residual " << sci(best.residual) << " against "
      << sci(d.baseResidual) << " for the correct reference): breaks " << best.criterion;
    if (d.ranked.size() > 1) {
      s << "; runner-up " << d.ranked[1].name << " (residual " << sci(d.ranked[1].residual) << ")";
    }
  } else {
    s << "no known mistake explains the difference (best "
      << (d.ranked.empty() ? "none" : d.ranked.front().name) << ", residual "
      << (d.ranked.empty() ? sci(0.0) : sci(d.ranked.front().residual)) << " against "
      << sci(d.baseResidual) << "); look at pixels";
    for (const auto& p : d.worstPixels) s << " (" << p[0] << "," << p[1] << ")";
  }
  s << ".";
  if (d.specularModel != "undetermined") s << " Specular model: " << d.specularModel << ".";
  d.summary = s.str();
  return d;
}

}  // namespace truelight::reports
