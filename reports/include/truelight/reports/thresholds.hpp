// The gate's thresholds, versioned beside the suite (tests/suite/thresholds.json):
//   {"format": "truelight-thresholds/1", "stableMaxError": 1e-3, "unstableTolerance": 0.05,
//    "unstableMaxFraction": 0.01, "measured": {...free-form notes...}}
#pragma once

#include <filesystem>
#include <string>

#include "truelight/reports/compare.hpp"

namespace truelight::reports {

// Throws std::invalid_argument naming the file, the JSON pointer and the problem: a missing or
// too large file (files::maxJsonBytes()), a duplicate or unknown key, a wrong format tag, an
// error threshold (stableMaxError, unstableTolerance) that is not a finite number in (0, 1), a
// fraction (unstableMaxFraction) not in [0, 1]. "description" (a string) and "measured" (notes
// of any form) are allowed.
Thresholds loadThresholds(const std::filesystem::path& file);
// The same from text already read; `file` names it in messages.
Thresholds parseThresholds(const std::string& text, const std::filesystem::path& file);

}  // namespace truelight::reports
