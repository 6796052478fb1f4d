// truelight_glsl_flatten SHADER [INCLUDE_DIR...]: prints SHADER with its includes resolved by the
// truelight loader, then the source-string table on stderr. Exit 1 on a loader error.
#include <filesystem>
#include <iostream>
#include <vector>

#include "truelight/shading/glsl_source.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: truelight_glsl_flatten SHADER [INCLUDE_DIR...]\n";
    return 2;
  }
  std::vector<std::filesystem::path> includeDirs(argv + 2, argv + argc);
  try {
    truelight::shading::GlslSource source = truelight::shading::loadGlslFile(argv[1], includeDirs);
    std::cout << source.text;
    for (size_t i = 0; i < source.files.size(); ++i) {
      std::cerr << "source string " << i << ": " << source.files[i].string() << "\n";
    }
  } catch (const truelight::shading::GlslSourceError& error) {
    std::cerr << error.what() << "\n";
    return 1;
  }
  return 0;
}
