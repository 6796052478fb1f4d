#include "truelight/rt_reference/embree_device.hpp"

#include <utility>

namespace truelight::rt {

namespace {

const char* errorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognized error";
}

}  // namespace

EmbreeDevice::EmbreeDevice(const std::string& config) {
  device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!device_) {
    throw EmbreeError("rtcNewDevice(\"" + config +
                      "\") failed: " + errorName(rtcGetDeviceError(nullptr)));
  }
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

EmbreeDevice::EmbreeDevice(EmbreeDevice&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)) {}

EmbreeDevice& EmbreeDevice::operator=(EmbreeDevice&& other) noexcept {
  if (this != &other) {
    if (device_) rtcReleaseDevice(device_);
    device_ = std::exchange(other.device_, nullptr);
  }
  return *this;
}

void EmbreeDevice::check(const char* what) const {
  const RTCError code = rtcGetDeviceError(device_);
  if (code != RTC_ERROR_NONE) {
    throw EmbreeError(std::string("Embree: ") + what + ": " + errorName(code));
  }
}

EmbreeScene::EmbreeScene(const EmbreeDevice& device) {
  scene_ = rtcNewScene(device.handle());
  device.check("rtcNewScene");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
}

EmbreeScene::EmbreeScene(EmbreeScene&& other) noexcept
    : scene_(std::exchange(other.scene_, nullptr)) {}

EmbreeScene& EmbreeScene::operator=(EmbreeScene&& other) noexcept {
  if (this != &other) {
    if (scene_) rtcReleaseScene(scene_);
    scene_ = std::exchange(other.scene_, nullptr);
  }
  return *this;
}

}  // namespace truelight::rt
