// The gate's thresholds, versioned beside the suite (tests/suite/thresholds.json):
//   {"format": "truelight-thresholds/1", "stableMaxError": 1e-3, "unstableTolerance": 0.05,
//    "unstableMaxFraction": 0.01, "measured": {...free-form notes...}}
#pragma once

#include <filesystem>

#include "truelight/reports/compare.hpp"

namespace truelight::reports {

// Throws std::invalid_argument naming the file and the JSON member on a missing
// file, a wrong format tag or a value that is not a positive number.
Thresholds loadThresholds(const std::filesystem::path& file);

}  // namespace truelight::reports
