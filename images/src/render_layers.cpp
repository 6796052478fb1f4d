#include "truelight/images/render_layers.hpp"

#include <algorithm>
#include <string>

namespace truelight::images::layers {

LayeredImage makeRenderImage(int width, int height) {
  LayeredImage image(width, height);
  image.addLayer(kColor, {"R", "G", "B", "A"});
  image.addLayer(kPosition, {"X", "Y", "Z"});
  image.addLayer(kNormal, {"X", "Y", "Z"});
  image.addLayer(kUv, {"U", "V"});
  image.addLayer(kObject, {"id"});
  image.addLayer(kLighting, {"R", "G", "B"});
  auto& ids = image.channel(std::string(kObject) + ".id");
  std::fill(ids.begin(), ids.end(), -1.0f);
  return image;
}

LayeredImage makeReferenceImage(int width, int height, bool supersampled) {
  LayeredImage image = makeRenderImage(width, height);
  image.addLayer(kMask, {"Y"});
  // Single-channel layers are `.Y`, as viewers expect; what the value means is in the header.
  image.setAttribute(std::string("layer.") + kMask + ".Y", mask::kMeaning);
  image.addLayer(kGlassSorted, {"R", "G", "B", "A"});
  image.addLayer(kColorLodMin, {"R", "G", "B", "A"});
  image.addLayer(kColorLodMax, {"R", "G", "B", "A"});
  if (supersampled) image.addLayer(kColorSupersampled, {"R", "G", "B", "A"});
  return image;
}

}  // namespace truelight::images::layers
