// The machine cannot do what was asked (no EGL display, no OpenGL 3.3 core context...): not a bug
// in truelight nor in its input. Programs report it and exit with code 3; GL tests skip on it.
#pragma once

#include <stdexcept>

namespace truelight {

class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace truelight
