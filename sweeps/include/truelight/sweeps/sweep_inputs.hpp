// What a sweep reads and where it writes, checked before it measures anything, so that bad input
// is exit 2 with nothing measured and nothing written (docs/SECURITY.md):
//  - each chart's scene loads (scenes::loadScene, its variant), and so does the scene as every
//    one of its points patches it (the chart's patch, the value's, each method's, in that order):
//    a negative shininess, an unknown key or a bad value is refused there;
//  - a patch names only members the scene has in its named collections (meshes, textures,
//    cubemaps, materials, objects, cameras, lights/spots, variants): a misspelt material would
//    otherwise be created by the merge and change nothing;
//  - the chart's camera exists; each gl method's shader folder exists and its fault is known;
//    each rt method's hypothesis is known.
// Every problem throws ConfigError naming the configuration file, the JSON pointer and the point.
#pragma once

#include <filesystem>
#include <utility>
#include <vector>

#include "truelight/sweeps/config.hpp"

namespace truelight::sweeps {

void checkSweepInputs(const SweepConfig& config);

// The folder a sweep replaces whole (files::StagedFolder) must be new, an empty folder, or an
// earlier sweep's (results.json of format truelight-sweep/1): never a folder holding other
// files, and never the current folder or one above it. Throws ConfigError.
void checkSweepOutFolder(const std::filesystem::path& dir);

// The size of each chart's largest image (the chart's size, or the size parameter's largest).
std::vector<std::pair<int, int>> largestImages(const SweepConfig& config);

}  // namespace truelight::sweeps
