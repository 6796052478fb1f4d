// The errors the scenes module throws. Every problem in a scene file becomes a SceneError whose
// message is `FILE: /json/pointer: problem` (docs/SCENE_FORMAT.md); a file that another file
// refers to (an image, a model) that cannot be used becomes an AssetError, `PATH: problem`,
// which the scene loader rethrows as a SceneError pointing at the key that names the file.
#pragma once

#include <stdexcept>
#include <string>

namespace truelight::scenes {

class SceneError : public std::runtime_error {
 public:
  // location: the file, `FILE (variant NAME)` for a variant, or `FILE:LINE:COLUMN` for a JSON
  // syntax error. pointer: RFC 6901, empty for the whole document (then left out of what()).
  SceneError(std::string location, std::string pointer, std::string problem);

  const std::string& location() const { return location_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string location_;
  std::string pointer_;
  std::string problem_;
};

class AssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace truelight::scenes
