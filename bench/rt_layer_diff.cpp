// Compares a rasterizer render with the reference, layer by layer, on the reference's stable
// pixels (mask.Y == 0) and on all pixels: worst and mean absolute difference per channel, the
// worst pixel, and the pixels where the colour differs by more than a threshold. A measuring
// tool for the reference's precision, not the comparison the reports module makes.
//   rt_layer_diff RASTER.exr REFERENCE.exr [THRESHOLD]
//   rt_layer_diff RASTER.exr REFERENCE.exr --at X Y    (every layer at one pixel)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "truelight/images/layered_image.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: rt_layer_diff RASTER.exr REFERENCE.exr [THRESHOLD]\n");
    return 2;
  }
  using truelight::images::LayeredImage;
  const LayeredImage raster = truelight::images::readImage(argv[1]);
  const LayeredImage reference = truelight::images::readImage(argv[2]);
  if (argc == 6 && std::string(argv[3]) == "--at") {
    const std::size_t i = static_cast<std::size_t>(std::atoi(argv[5])) * raster.width() +
                          static_cast<std::size_t>(std::atoi(argv[4]));
    for (const std::string& name : reference.channelNames()) {
      std::printf("%-22s raster %-12.7g reference %.7g\n", name.c_str(),
                  raster.hasChannel(name) ? raster.channel(name)[i] : NAN,
                  reference.channel(name)[i]);
    }
    return 0;
  }
  const double threshold = argc > 3 ? std::atof(argv[3]) : 1e-4;
  if (raster.width() != reference.width() || raster.height() != reference.height()) {
    std::fprintf(stderr, "sizes differ\n");
    return 2;
  }
  const auto& mask = reference.channel("mask.Y");
  const std::size_t n = mask.size();
  std::size_t stable = 0;
  for (float m : mask) stable += (m == 0.0f) ? 1 : 0;
  std::printf("%zu pixels, %zu stable (%.2f%%)\n", n, stable, 100.0 * stable / n);
  for (const std::string& name : raster.channelNames()) {
    if (!reference.hasChannel(name)) continue;
    const auto& a = raster.channel(name);
    const auto& b = reference.channel(name);
    double worst = 0.0, sum = 0.0, worstAll = 0.0;
    std::size_t worstAt = 0, over = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = std::abs(static_cast<double>(a[i]) - b[i]);
      worstAll = std::max(worstAll, d);
      if (mask[i] != 0.0f) continue;
      sum += d;
      over += d > threshold ? 1 : 0;
      if (d > worst) {
        worst = d;
        worstAt = i;
      }
    }
    std::printf(
        "%-14s stable: worst %.3g at (%zu, %zu) raster %.7g reference %.7g, mean %.3g, "
        "%zu over %.g; all pixels: worst %.3g\n",
        name.c_str(), worst, worstAt % raster.width(), worstAt / raster.width(), a[worstAt],
        b[worstAt], stable ? sum / stable : 0.0, over, threshold, worstAll);
  }
  // Colour against the reference's LOD range: outside [min(lo, hi), max(lo, hi)] by more than
  // the threshold, on stable pixels where both renderers see the same object.
  const char* rgba[4] = {"R", "G", "B", "A"};
  const auto& idA = raster.channel("object.id");
  const auto& idB = reference.channel("object.id");
  std::size_t sameObject = 0, outside = 0, coverage = 0;
  double worst = 0.0;
  std::size_t worstAt = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (mask[i] != 0.0f) continue;
    if (idA[i] != idB[i]) {
      ++coverage;
      continue;
    }
    ++sameObject;
    double excess = 0.0;
    for (const char* c : rgba) {
      const double v = raster.channel(std::string("color.") + c)[i];
      const double lo = reference.channel(std::string("colorLodMin.") + c)[i];
      const double hi = reference.channel(std::string("colorLodMax.") + c)[i];
      excess = std::max(excess, std::max(std::min(lo, hi) - v, v - std::max(lo, hi)));
    }
    if (excess > threshold) {
      ++outside;
      if (std::getenv("RT_DIFF_LIST") && outside <= 40) {
        std::printf("  outside: (%zu, %zu) object %g excess %.3g\n", i % raster.width(),
                    i / raster.width(), idB[i], excess);
      }
    }
    if (excess > worst) {
      worst = excess;
      worstAt = i;
    }
  }
  std::printf(
      "stable pixels: %zu with another object id; of %zu with the same, %zu outside the "
      "LOD range by more than %.g, worst %.3g at (%zu, %zu) (object %g)\n",
      coverage, sameObject, outside, threshold, worst, worstAt % raster.width(),
      worstAt / raster.width(), idB[worstAt]);
  return 0;
}
