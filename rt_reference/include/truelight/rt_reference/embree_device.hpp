// An Embree device and scene as RAII, move-only handles. Errors reported by Embree's device
// callback are turned into exceptions at the call that caused them.
#pragma once

#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>

namespace truelight::rt {

// An Embree call failed; the message names the call and Embree's error. Embree fails on the
// machine, not on the input (an unsupported CPU, no memory, a bad device configuration): the
// truelight command exits 3 (the environment cannot render).
class EmbreeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EmbreeDevice {
 public:
  // `config` is Embree's device configuration string (e.g. "threads=2").
  explicit EmbreeDevice(const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(EmbreeDevice&& other) noexcept;
  EmbreeDevice& operator=(EmbreeDevice&& other) noexcept;
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice handle() const { return device_; }
  // Throws EmbreeError if the device recorded an error since the last check; `what` names the
  // operation for the message.
  void check(const char* what) const;

 private:
  RTCDevice device_ = nullptr;
};

class EmbreeScene {
 public:
  explicit EmbreeScene(const EmbreeDevice& device);
  ~EmbreeScene();
  EmbreeScene(EmbreeScene&& other) noexcept;
  EmbreeScene& operator=(EmbreeScene&& other) noexcept;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }

 private:
  RTCScene scene_ = nullptr;
};

}  // namespace truelight::rt
