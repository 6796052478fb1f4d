// The comparison of a rasterizer's render with the reference's, pixel by pixel: the error layers
// (one multi-layer EXR per view) and the statistics per view and per object, counted separately
// over stable pixels (conditioning mask 0, judged strictly) and unstable ones (judged with a
// neighbourhood tolerance). It knows only LayeredImages, never the renderers.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "truelight/images/layered_image.hpp"

namespace truelight::reports {

// What a view must satisfy to pass (tests/suite/thresholds.json, loaded by thresholds.hpp).
struct Thresholds {
  // The largest colour error (max over R, G, B of the distance to the reference's LOD range)
  // allowed on a stable pixel.
  double stableMaxError = 1e-3;
  // An unstable pixel fails when its colour is farther than this from the reference at every
  // pixel of its 3x3 neighbourhood (and from their LOD ranges).
  double unstableTolerance = 0.05;
  // The fraction of unstable pixels allowed to fail.
  double unstableMaxFraction = 0.01;
};

// The colour error over a set of pixels.
struct ErrorStats {
  long long pixels = 0;
  double mean = 0.0;
  double rms = 0.0;
  double max = 0.0;
  int maxX = -1, maxY = -1;  // the pixel of the maximum (-1: no pixel)
  std::array<float, 3> maxRaster{};
  std::array<float, 3> maxReference{};
  double psnr = 0.0;  // dB, peak 1, from the RMS (capped at 200: 200 is also an exact match)
  double fractionOver = 0.0;  // the fraction over the threshold that applies to the set
};

// The error of the auxiliary layers (where both images have them), over pixels where both
// sides drew the same object.
struct AuxStats {
  bool present = false;
  double meanNormalAngleDeg = 0.0, maxNormalAngleDeg = 0.0;
  double meanPositionError = 0.0, maxPositionError = 0.0;
  double meanUvError = 0.0, maxUvError = 0.0;
  long long objectMismatches = 0;  // pixels whose object ids differ
};

struct ObjectStats {
  int id = -1;  // object.id of the reference (-1: the sky)
  ErrorStats stable;
  ErrorStats unstable;
};

struct ViewComparison {
  int width = 0, height = 0;
  ErrorStats stable;
  ErrorStats unstable;
  std::vector<ObjectStats> objects;  // by id, the sky (-1) first; only ids that occur
  AuxStats aux;
  // Stable pixels judged strictly against a texture LOD range (the reference's colorLodMin and
  // colorLodMax differ there), and, where the reference has no mask, pixels judged as unstable
  // for an object or outline edge next to them (compare.cpp says why).
  long long lodRange = 0;
  long long edgeUnstable = 0;
  bool pass = false;
  // threshold / measured (large: far from failing); +infinity where the measured value is 0.
  double stableMargin = 0.0;
  double unstableMargin = 0.0;  // unstableMaxFraction / measured fraction, the same way
  // The judged error per pixel: strict on stable pixels, neighbourhood on unstable ones.
  std::vector<float> error;
  // raster.RGBA, reference.RGBA, diff.RGB, absdiff.RGB, relerr.Y, error.Y, mask.Y, the heat map
  // as the default layer (images::kDefaultLayer: plain R, G, B in the EXR)
  // and the auxiliary error layers (normalAngle.Y...); the meaning of mask.Y and normalAngle.Y
  // as the attributes layer.mask.Y and layer.normalAngle.Y (docs/REPORTS.md, "EXR layers").
  images::LayeredImage layers{1, 1};
};

// The colour channel names a render must have to be compared.
const std::vector<std::string>& colorChannels();

// Which of the reference's colours the raster is judged against (docs/READINGS.md): its colour,
// plus a delta layer where another reading changes it by a known amount (exactly, everywhere),
// and widened to bounds layers where readings differ on known pixels. Layers are R, G, B; an
// empty name is none.
struct ReadingView {
  std::string delta;
  std::string boundsMin, boundsMax;
};

// Compares a raster render with a reference render of the same size (render_layers.hpp). The
// reference's mask.Y, colorLodMin/Max and the auxiliary layers are used where present, and
// the layers `reading` names. Colours are judged as the course's 8-bit framebuffer stores them,
// clamped to [0, 1] on both sides (a colour above 1 shows as 1 on the student's screen); the
// error layers and the statistics' colours keep the unclamped values. Throws BadImages for
// different sizes or missing colour channels (or a layer `reading` names).
ViewComparison compareViews(const images::LayeredImage& raster,
                            const images::LayeredImage& reference, const Thresholds& thresholds,
                            const ReadingView& reading = {});

// compareViews(...).pass without the error layers and the statistics, and returning as soon as
// a stable pixel fails: for trying many readings.
bool passes(const images::LayeredImage& raster, const images::LayeredImage& reference,
            const Thresholds& thresholds, const ReadingView& reading = {});

// The residual of a candidate explanation: the mean over every pixel of the neighbourhood
// colour error between `raster` and `candidate` (0: the candidate explains the image), clamped
// as compareViews clamps.
std::vector<float> neighbourhoodError(const images::LayeredImage& raster,
                                      const images::LayeredImage& candidate,
                                      const ReadingView& reading = {});

// Two images cannot be compared; the message says why.
class BadImages : public images::ImageIoError {
 public:
  using images::ImageIoError::ImageIoError;
};

// A false colour for an error value: black at 0, then blue, cyan, green, yellow, red on a log
// scale from 1e-6 to 1, white above 1.
std::array<float, 3> heatColor(float error);

}  // namespace truelight::reports
