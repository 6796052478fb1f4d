// Prints an EXR's string header attributes as one JSON object, read with OpenEXR's own API (not
// truelight's reader): what tev, Nuke and OpenImageIO see. usage: exr_attributes FILE.exr
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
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
    std::cout << attributes.dump(1) << "\n";
  } catch (const std::exception& e) {
    std::cerr << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
}
