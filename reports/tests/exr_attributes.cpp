// Prints an EXR's string header attributes as one JSON object, read with OpenEXR's own API (not
// truelight's reader): what tev, Nuke and OpenImageIO see; and, under "exr:channels" and
// "exr:chromaticities", its channel names and its chromaticities (red, green, blue, white x y).
// usage: exr_attributes FILE.exr
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <exception>
#include <iostream>

#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: exr_attributes FILE.exr\n";
    return 2;
  }
  try {
    const Imf::InputFile in(argv[1]);
    nlohmann::json attributes = nlohmann::json::object();
    for (auto it = in.header().begin(); it != in.header().end(); ++it) {
      if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) {
        attributes[it.name()] = text->value();
      }
    }
    nlohmann::json channels = nlohmann::json::array();
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
      channels.push_back(it.name());
    }
    attributes["exr:channels"] = channels;
    if (Imf::hasChromaticities(in.header())) {
      const Imf::Chromaticities& c = Imf::chromaticities(in.header());
      attributes["exr:chromaticities"] = {c.red.x,  c.red.y,  c.green.x, c.green.y,
                                          c.blue.x, c.blue.y, c.white.x, c.white.y};
    }
    std::cout << attributes.dump(1) << "\n";
  } catch (const std::exception& e) {
    std::cerr << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
}
