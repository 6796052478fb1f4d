#include "output_strips.hpp"

#include <string>

namespace truelight::rt::detail {

float* plane(images::LayeredImage& image, const char* layer, const char* channel) {
  return image.channel(std::string(layer) + "." + channel).data();
}

Planes planesOf(images::LayeredImage& image, bool supersampled) {
  Planes p{};
  const char* rgba[4] = {"R", "G", "B", "A"};
  const char* xyz[3] = {"X", "Y", "Z"};
  int k = 0;
  for (const char* layer :
       {layers::kColor, layers::kColorLodMin, layers::kColorLodMax, layers::kGlassSorted}) {
    for (const char* c : rgba) p.channel[k++] = plane(image, layer, c);
  }
  for (const char* layer : {layers::kPosition, layers::kNormal}) {
    for (const char* c : xyz) p.channel[k++] = plane(image, layer, c);
  }
  for (int c = 0; c < 3; ++c) p.channel[k++] = plane(image, layers::kLighting, rgba[c]);
  p.channel[k++] = plane(image, layers::kUv, "U");
  p.channel[k++] = plane(image, layers::kUv, "V");
  p.channel[k++] = plane(image, layers::kObject, "id");
  p.channel[k++] = plane(image, layers::kMask, "Y");
  for (int c = 0; c < 4; ++c) {
    p.supersampled[c] = supersampled ? plane(image, layers::kColorSupersampled, rgba[c]) : nullptr;
  }
  return p;
}

// The frame's layers: the reference's (render_layers.hpp), and the readings layers where asked.
images::LayeredImage referenceImage(int width, int height, const ReferenceSettings& settings) {
  images::LayeredImage image =
      layers::makeReferenceImage(width, height, settings.samplesPerAxis > 1);
  if (settings.readingLayers) {
    for (const std::string& layer : readingLayerNames()) image.addLayer(layer, {"R", "G", "B"});
  }
  return image;
}

// The readings layers' planes in readingLayerNames' order, R, G, B each (none without them).
std::vector<float*> readingPlanesOf(images::LayeredImage& image,
                                    const ReferenceSettings& settings) {
  std::vector<float*> planes;
  if (!settings.readingLayers) return planes;
  for (const std::string& layer : readingLayerNames()) {
    for (const char* c : {"R", "G", "B"}) planes.push_back(plane(image, layer.c_str(), c));
  }
  return planes;
}

}  // namespace truelight::rt::detail
