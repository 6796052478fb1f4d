// The bodies of the suite and thresholds fuzz targets, shared with the always-run regression test
// (reports/tests/ci_inputs_test.cpp, over the seeds and every finding kept in corpus/): parse the
// text as the gate reads the file. std::invalid_argument (naming the file, the pointer and the
// problem) is the only way the loaders may refuse an input; any other exception escapes, and the
// callers treat it as a bug.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "truelight/reports/suite.hpp"
#include "truelight/reports/thresholds.hpp"

namespace truelight::reports::fuzzing {

// Whether the text was accepted. A suite's scene paths are resolved in a folder that does not
// exist, so that no input reads a file (an accepted suite names absolute paths of real files).
inline bool parseSuiteText(const std::string& text) {
  try {
    const Suite suite = parseSuite(text, "/nonexistent-truelight-fuzz/suite.json");
    if (suite.entries.empty()) throw std::logic_error("a suite without views was accepted");
    for (const SuiteEntry& e : suite.entries) {
      if (e.variants.empty()) throw std::logic_error("a view without variants was accepted");
    }
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

inline bool parseThresholdsText(const std::string& text) {
  try {
    const Thresholds t = parseThresholds(text, "fuzz/thresholds.json");
    const auto error = [](double v) { return std::isfinite(v) && v > 0.0 && v < 1.0; };
    if (!error(t.stableMaxError) || !error(t.unstableTolerance) ||
        !(t.unstableMaxFraction >= 0.0 && t.unstableMaxFraction <= 1.0)) {
      throw std::logic_error("thresholds out of range were accepted");
    }
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

}  // namespace truelight::reports::fuzzing
