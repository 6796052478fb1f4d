// Why a view fails: the reference rendered with each known mistake switched on (rt_reference's
// hypotheses), ranked by how well each explains the rasterizer's image, with the course criterion
// the best one breaks. The renders come from a callback, so this file needs no renderer.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "truelight/reports/compare.hpp"

namespace truelight::reports {

struct Candidate {
  std::string name;       // a hypothesis ("no-attenuation"), a pair ("a+b") or a region cause
  std::string criterion;  // the course criterion it breaks ("E11 spot")
  double residual = 0.0;  // mean neighbourhood colour error of the raster against it
};

struct Diagnosis {
  bool ran = false;
  double baseResidual = 0.0;      // the same measure against the correct reference
  std::vector<Candidate> ranked;  // best first
  bool explained = false;         // the best candidate explains the failure
  std::string specularModel;      // "Phong", "Blinn" or "undetermined"
  // The accepted reading (docs/READINGS.md) the view was judged under, for people; where none
  // matches, the nearest one, which the hypotheses were rendered under.
  std::string reading;
  std::string summary;                          // one sentence for people
  std::vector<std::array<int, 2>> worstPixels;  // where to look when nothing explains it
};

// The course criterion a hypothesis breaks ("E13 normalization after rasterization").
std::string criterionOf(const std::string& hypothesis);

// Renders the reference of the same view with one hypothesis on (throws when it cannot).
using HypothesisRenderer = std::function<images::LayeredImage(const std::string& hypothesis)>;

// Ranks `hypotheses` (names rt_reference accepts) against the raster image of a failed view.
// A candidate explains the failure when its residual is under a quarter of the correct
// reference's, or when the raster passes `thresholds` against the candidate's render. Pairs of the
// four best are tried (per pixel, the nearer of the two: mistakes acting on different pixels) when
// no single one explains it; region causes (glass order E5, outlines E6-E9) are looked at from
// the mask and the colours.
Diagnosis diagnose(const images::LayeredImage& raster, const images::LayeredImage& reference,
                   const ViewComparison& comparison, const std::vector<std::string>& hypotheses,
                   const HypothesisRenderer& render, const Thresholds& thresholds);

// Which of two readings a raster follows where they differ: the pixels where the reference's
// colour under `view` and that colour plus the layer `alternative` (R, G, B), both clamped as
// compareViews clamps, differ by more than `tolerance` (the stable pixels' threshold) and one of
// them is within a quarter of it of the raster, counted by the nearer.
struct ReadingVote {
  long long frame = 0, alternative = 0;
};
ReadingVote voteReading(const images::LayeredImage& raster, const images::LayeredImage& reference,
                        const ReadingView& view, const std::string& alternative, double tolerance);
// The same between two references (each under its view): `frame` counts for the first.
ReadingVote voteBetween(const images::LayeredImage& raster, const images::LayeredImage& frame,
                        const ReadingView& frameView, const images::LayeredImage& other,
                        const ReadingView& otherView, double tolerance);

// Phong or Blinn, from the pixels where the Phong and Blinn references differ by more than 0.01
// and one of them is within 0.01 of the raster: the one the raster is nearer on most of them;
// "undetermined" when no pixel tells them apart.
std::string specularModelOf(const images::LayeredImage& raster, const images::LayeredImage& phong,
                            const images::LayeredImage& blinn);

}  // namespace truelight::reports
