// References (and the hypothesis renders the diagnosis asks for) do not depend on the
// submission: one run keeps them in memory (least recently used first out, within a byte
// budget) and on disk across runs. A disk entry is a deflated, CRC-checked file named by the
// SHA-256 of its key (the caller's key names the scene's content, variant, camera, size, probe,
// hypothesis or reading and truelight's build), written under a temporary name and renamed, so
// a reader never sees half a file; an entry that does not read back whole, or reads back with
// another size or without a colour, is rendered again and replaced. The folder can be deleted
// at any time. Reading an entry back costs about what rendering a 320x180 probe does, so only
// the references every submission needs go to disk (Persist::Disk); the diagnosis's hypothesis
// renders stay in memory (Persist::MemoryOnly).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <string>

#include "truelight/images/layered_image.hpp"

namespace truelight::grading {

struct RenderCacheStats {
  long memoryHits = 0, diskHits = 0, renders = 0, rebuilt = 0;  // rebuilt: corrupt disk entries
  double renderSeconds = 0.0, diskSeconds = 0.0;  // rendering misses; reading and writing disk
};

class RenderCache {
 public:
  // diskDir "" : memory only. The folder is made (mode 0700) on first write.
  RenderCache(std::filesystem::path diskDir, std::size_t memoryBytes);

  enum class Persist { Disk, MemoryOnly };

  // The image for `key`, of width x height: from memory, else from disk, else from render()
  // (then kept in memory, and on disk as `persist` says). Exceptions from render() pass
  // through; disk errors only make the cache skip the disk.
  images::LayeredImage get(const std::string& key, int width, int height,
                           const std::function<images::LayeredImage()>& render,
                           Persist persist = Persist::Disk);

  const RenderCacheStats& stats() const { return stats_; }
  std::filesystem::path fileFor(const std::string& key) const;

 private:
  using Shared = std::shared_ptr<const images::LayeredImage>;
  void remember(const std::string& key, Shared image);
  Shared fromDisk(const std::string& key, int width, int height);
  void toDisk(const std::string& key, const images::LayeredImage& image);

  std::filesystem::path diskDir_;
  std::size_t memoryBytes_, heldBytes_ = 0;
  std::list<std::string> recent_;  // most recent first
  struct Held {
    Shared image;
    std::size_t bytes;
    std::list<std::string>::iterator position;
  };
  std::map<std::string, Held> held_;
  RenderCacheStats stats_;
};

// The default disk folder: $XDG_CACHE_HOME/truelight/references, else
// $HOME/.cache/truelight/references, else "" (no disk cache).
std::filesystem::path defaultCacheDir();

}  // namespace truelight::grading
