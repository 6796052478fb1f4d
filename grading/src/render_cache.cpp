#include "truelight/grading/render_cache.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>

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

// A disk entry: "TLREF002", the payload's size (u64) and CRC-32 (u32), then the payload deflated
// (zlib, level 1: most layers are constant or zero, so entries are about 18 times smaller and
// written faster than the raw planes). The payload: width, height, the channel count (u32 each),
// each channel's name (u32 length, bytes), then the planes (float32, row-major, in that order).
constexpr char kMagic[8] = {'T', 'L', 'R', 'E', 'F', '0', '0', '2'};
constexpr std::uint32_t kMaxChannels = 256;
constexpr std::uint64_t kMaxPayload = std::uint64_t{1} << 30;

template <typename T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <typename T>
bool get(const std::string& bytes, std::size_t& at, T& v) {
  if (bytes.size() < at || bytes.size() - at < sizeof v) return false;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  at += sizeof v;
  return true;
}

std::uint32_t crcOf(const std::string& bytes) {
  return static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

std::string encode(const images::LayeredImage& image) {
  std::string payload;
  put(payload, static_cast<std::uint32_t>(image.width()));
  put(payload, static_cast<std::uint32_t>(image.height()));
  put(payload, static_cast<std::uint32_t>(image.channelNames().size()));
  for (const std::string& name : image.channelNames()) {
    put(payload, static_cast<std::uint32_t>(name.size()));
    payload += name;
  }
  for (const std::string& name : image.channelNames()) {
    const auto& plane = image.channel(name);
    payload.append(reinterpret_cast<const char*>(plane.data()), plane.size() * sizeof(float));
  }
  uLongf packedSize = compressBound(static_cast<uLong>(payload.size()));
  std::string packed(packedSize, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize,
                reinterpret_cast<const Bytef*>(payload.data()), static_cast<uLong>(payload.size()),
                1) != Z_OK) {
    return {};
  }
  packed.resize(packedSize);
  std::string out(kMagic, sizeof kMagic);
  put(out, static_cast<std::uint64_t>(payload.size()));
  put(out, crcOf(payload));
  return out + packed;
}

// The image, or nullptr for bytes that are not a whole, intact entry of that size.
std::shared_ptr<const images::LayeredImage> decode(const std::string& bytes, int width,
                                                   int height) {
  std::size_t at = sizeof kMagic;
  std::uint64_t size = 0;
  std::uint32_t crc = 0;
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0 ||
      !get(bytes, at, size) || !get(bytes, at, crc) || size > kMaxPayload) {
    return nullptr;
  }
  std::string payload(size, '\0');
  uLongf unpacked = static_cast<uLongf>(size);
  if (uncompress(reinterpret_cast<Bytef*>(payload.data()), &unpacked,
                 reinterpret_cast<const Bytef*>(bytes.data() + at),
                 static_cast<uLong>(bytes.size() - at)) != Z_OK ||
      unpacked != size || crcOf(payload) != crc) {
    return nullptr;
  }
  at = 0;
  std::uint32_t w = 0, h = 0, count = 0;
  if (!get(payload, at, w) || !get(payload, at, h) || !get(payload, at, count) ||
      static_cast<int>(w) != width || static_cast<int>(h) != height || count == 0 ||
      count > kMaxChannels) {
    return nullptr;
  }
  auto image = std::make_shared<images::LayeredImage>(width, height);
  std::vector<std::string> names;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t length = 0;
    if (!get(payload, at, length) || payload.size() - at < length) return nullptr;
    const std::string name = payload.substr(at, length);
    at += length;
    const auto dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) return nullptr;
    try {
      image->addLayer(name.substr(0, dot), {name.substr(dot + 1)});
    } catch (const std::invalid_argument&) {
      return nullptr;
    }
    names.push_back(name);
  }
  const std::size_t planeBytes = static_cast<std::size_t>(w) * h * sizeof(float);
  if (payload.size() - at != planeBytes * count) return nullptr;
  for (const std::string& name : names) {
    std::memcpy(image->channel(name).data(), payload.data() + at, planeBytes);
    at += planeBytes;
  }
  if (!image->hasChannel("color.R") || !image->hasChannel("color.A")) return nullptr;
  return image;
}

}  // namespace

RenderCache::RenderCache(std::filesystem::path diskDir, std::size_t memoryBytes)
    : diskDir_(std::move(diskDir)), memoryBytes_(memoryBytes) {}

std::filesystem::path RenderCache::fileFor(const std::string& key) const {
  return diskDir_.empty() ? std::filesystem::path() : diskDir_ / (sha256Hex(key) + ".tlref");
}

images::LayeredImage RenderCache::get(const std::string& key, int width, int height,
                                      const std::function<images::LayeredImage()>& render,
                                      Persist persist) {
  if (const auto it = held_.find(key); it != held_.end() && it->second.image->width() == width &&
                                       it->second.image->height() == height) {
    ++stats_.memoryHits;
    recent_.splice(recent_.begin(), recent_, it->second.position);
    return *it->second.image;
  }
  if (Shared image = persist == Persist::Disk ? fromDisk(key, width, height) : nullptr) {
    ++stats_.diskHits;
    remember(key, image);
    return *image;
  }
  const auto start = std::chrono::steady_clock::now();
  auto image = std::make_shared<const images::LayeredImage>(render());
  stats_.renderSeconds += since(start);
  ++stats_.renders;
  if (persist == Persist::Disk) toDisk(key, *image);
  remember(key, image);
  return *image;
}

void RenderCache::remember(const std::string& key, Shared image) {
  if (const auto it = held_.find(key); it != held_.end()) {
    heldBytes_ -= it->second.bytes;
    recent_.erase(it->second.position);
    held_.erase(it);
  }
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
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return nullptr;  // no entry
  const auto start = std::chrono::steady_clock::now();
  std::string bytes(size, '\0');
  std::ifstream in(file, std::ios::binary);
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  Shared image = in ? decode(bytes, width, height) : nullptr;
  stats_.diskSeconds += since(start);
  if (image) return image;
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
  // Written beside the entry under a name of this process, then renamed: a reader sees the old
  // entry, none, or the whole new one. A full or read-only disk costs speed, never a grade.
  const std::filesystem::path file = fileFor(key);
  const std::filesystem::path temporary =
      file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(getpid()));
  const std::string bytes = encode(image);
  if (bytes.empty()) return;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (out) std::filesystem::rename(temporary, file, ec);
  }
  std::filesystem::remove(temporary, ec);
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
