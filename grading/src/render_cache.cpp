#include "truelight/grading/render_cache.hpp"

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>

#include "truelight/grading/content_hash.hpp"

namespace truelight::grading {

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::size_t bytesOf(const images::LayeredImage& image) {
  return image.channelNames().size() * static_cast<std::size_t>(image.width()) *
         static_cast<std::size_t>(image.height()) * sizeof(float);
}

}  // namespace

RenderCache::RenderCache(std::filesystem::path diskDir, std::size_t memoryBytes)
    : diskDir_(std::move(diskDir)), memoryBytes_(memoryBytes) {}

std::filesystem::path RenderCache::fileFor(const std::string& key) const {
  return diskDir_.empty() ? std::filesystem::path() : diskDir_ / (sha256Hex(key) + ".exr");
}

images::LayeredImage RenderCache::get(const std::string& key, int width, int height,
                                      const std::function<images::LayeredImage()>& render) {
  if (const auto it = held_.find(key); it != held_.end()) {
    ++stats_.memoryHits;
    recent_.splice(recent_.begin(), recent_, it->second.position);
    return *it->second.image;
  }
  if (Shared image = fromDisk(key, width, height)) {
    ++stats_.diskHits;
    remember(key, image);
    return *image;
  }
  const auto start = std::chrono::steady_clock::now();
  auto image = std::make_shared<const images::LayeredImage>(render());
  stats_.renderSeconds += since(start);
  ++stats_.renders;
  toDisk(key, *image);
  remember(key, image);
  return *image;
}

void RenderCache::remember(const std::string& key, Shared image) {
  const std::size_t bytes = bytesOf(*image);
  if (bytes > memoryBytes_) return;
  while (heldBytes_ + bytes > memoryBytes_ && !recent_.empty()) {
    const auto oldest = held_.find(recent_.back());
    heldBytes_ -= oldest->second.bytes;
    held_.erase(oldest);
    recent_.pop_back();
  }
  recent_.push_front(key);
  held_[key] = {std::move(image), bytes, recent_.begin()};
  heldBytes_ += bytes;
}

RenderCache::Shared RenderCache::fromDisk(const std::string& key, int width, int height) {
  if (diskDir_.empty()) return nullptr;
  const std::filesystem::path file = fileFor(key);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return nullptr;
  const auto start = std::chrono::steady_clock::now();
  try {
    auto image = std::make_shared<const images::LayeredImage>(images::readImage(file));
    stats_.diskSeconds += since(start);
    if (image->width() == width && image->height() == height && image->hasChannel("color.R") &&
        image->hasChannel("color.A")) {
      return image;
    }
  } catch (const images::ImageIoError&) {
    stats_.diskSeconds += since(start);
  }
  ++stats_.rebuilt;
  std::filesystem::remove(file, ec);
  return nullptr;
}

void RenderCache::toDisk(const std::string& key, const images::LayeredImage& image) {
  if (diskDir_.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  if (!std::filesystem::is_directory(diskDir_, ec)) {
    std::filesystem::create_directories(diskDir_, ec);
    if (ec) return;
    ::chmod(diskDir_.c_str(), 0700);
  }
  try {
    images::writeExr(fileFor(key), image, images::ExrCompression::kZip);
  } catch (const images::ImageIoError&) {
    // A full or read-only disk costs speed, never a grade.
  }
  stats_.diskSeconds += since(start);
}

std::filesystem::path defaultCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/') {
    return std::filesystem::path(xdg) / "truelight/references";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') {
    return std::filesystem::path(home) / ".cache/truelight/references";
  }
  return {};
}

}  // namespace truelight::grading
