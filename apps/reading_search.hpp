// The search of `check` and `gate` for the accepted reading a rasterizer follows
// (docs/READINGS.md): the reference rendered under each family of readings (specular model and
// cel terms, rt::readingFamilies, the reference's default first) with its readings layers, and
// under each family the raster judged against every linear reading (spot ambient, texture tint)
// with the local readings' bounds, until one passes; then under the nearest reading itself.
// And the diagnosis of a view no reading matches, under the nearest reading.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render_request.hpp"
#include "truelight/reports/compare.hpp"
#include "truelight/reports/diagnosis.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"

namespace truelight::apps {

struct ReadingSearch {
  bool matched = false;
  // The family and linear reading found; or the nearest ones, with the local readings the raster
  // follows where they tell (the reading the hypotheses are rendered under).
  rt::ReferenceSettings settings;
  // What `reference` was rendered under, its readings layers on: a family's frame, or the
  // nearest reading's where the search rendered that too; `settings` itself where none matches.
  rt::ReferenceSettings frame;
  images::LayeredImage reference{1, 1};
  reports::ReadingView view;  // how the comparison reads it
  std::string specularModel;  // "Phong" or "Blinn"
  std::string description;    // the reading, for people
};

// Renders the reference of the view being judged under the given settings (renderReferenceUnder,
// or `grade`'s cache of it).
using ReferenceSource = std::function<images::LayeredImage(const rt::ReferenceSettings&)>;

// The reading the raster matches, or (none matching) the nearest family and its nearest linear
// and local readings (by the pixels' votes, reports::voteBetween), the reference rendered under
// that reading itself. Throws BadInput as renderWithReference does.
ReadingSearch searchReadings(const images::LayeredImage& raster, const ReferenceSource& render,
                             const reports::Thresholds& thresholds);

// The diagnosis of a view no reading matches (`search` unmatched, `comparison` the raster
// against its reference): the hypotheses rendered under the nearest reading. Where none explains
// the raster there, the best two are tried under every family at the default gate, and where one
// explains it under such a reading that reading becomes the nearest (`search` and `comparison`
// with it) and the diagnosis is rendered under it.
reports::Diagnosis diagnoseUnderReadings(const images::LayeredImage& raster,
                                         const ReferenceSource& render,
                                         const reports::Thresholds& thresholds,
                                         const std::vector<std::string>& hypotheses,
                                         ReadingSearch& search,
                                         reports::ViewComparison& comparison);

// The reference of `request` under `settings` (a family, a hypothesis). Throws BadInput for a
// setting, size or camera the reference refuses, or a scene state it does not model.
images::LayeredImage renderReferenceUnder(const RenderRequest& request,
                                          const rt::ReferenceSettings& settings);

}  // namespace truelight::apps
