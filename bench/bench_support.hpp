// What the benchmarks share: the project's street scene, loaded once per variant, and the thread
// count they run TBB with (TRUELIGHT_THREADS, default 2, set explicitly rather than left to TBB).
#pragma once

#include <cstdlib>
#include <map>
#include <string>

#include "truelight/scenes/scene_loader.hpp"

namespace truelight::bench {

inline const scenes::Scene& streetScene(const std::string& variant) {
  static std::map<std::string, scenes::Scene> loaded;
  auto found = loaded.find(variant);
  if (found == loaded.end()) {
    found = loaded
                .emplace(variant, scenes::loadScene(std::string(TRUELIGHT_SOURCE_DIR) +
                                                        "/scenes/street/street.json",
                                                    variant))
                .first;
  }
  return found->second;
}

inline int threadCount() {
  const char* threads = std::getenv("TRUELIGHT_THREADS");
  return threads ? std::atoi(threads) : 2;
}

}  // namespace truelight::bench
