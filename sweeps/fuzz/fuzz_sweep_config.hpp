// The body of the sweep configuration fuzz target, shared with the always-run regression test
// (sweeps/tests/config_test.cpp, over the seeds and every finding kept in corpus/): parse the text
// as `truelight sweep` reads its configuration, then build every point's patch and apply it to a
// small scene document, as the sweep does. ConfigError is the only way an input may be refused;
// any other exception escapes, and the callers treat it as a bug.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "truelight/sweeps/config.hpp"

namespace truelight::sweeps::fuzzing {

// A bound on the patches built per chart, so that an input of ten thousand values spends the
// fuzzer's time on reading, not on copying documents.
inline constexpr std::size_t kMaxPatchedPoints = 64;

// Whether the text was accepted. Its relative paths resolve in a folder that does not exist.
inline bool parseSweepConfigText(const std::string& text) {
  try {
    const SweepConfig config = parseConfig(text, "/nonexistent-truelight-fuzz/sweep.json");
    const nlohmann::json scene = {{"materials", {{"matte", {{"shininess", 30}}}}},
                                  {"meshes", {{"floor", {{"subdivisions", {4, 4}}}}}}};
    for (const Chart& chart : config.charts) {
      const Parameter& p = chart.parameter;
      const std::size_t values = p.name.empty() ? 1 : p.values.size();
      for (std::size_t i = 0; i < values && i * chart.methods.size() < kMaxPatchedPoints; ++i) {
        const nlohmann::json patch =
            p.name.empty() ? nlohmann::json() : patchFor(p, i, p.values[i]);
        for (const Method& m : chart.methods) {
          applyPatches(scene, {chart.patch, patch, m.patch}).dump();
        }
      }
    }
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

}  // namespace truelight::sweeps::fuzzing
