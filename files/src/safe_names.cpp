#include "truelight/files/safe_names.hpp"

#include <cstdint>
#include <cstdio>

namespace truelight::files {

namespace {

bool kept(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_' || c == '.';
}

std::uint32_t fnv1a(std::string_view text) {
  std::uint32_t hash = 2166136261u;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 16777619u;
  }
  return hash;
}

std::string lower(std::string text) {
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return text;
}

}  // namespace

std::string slug(std::string_view name) {
  std::string out;
  bool changed = name.empty();
  bool inRun = false;  // the last byte was replaced
  for (const char c : name) {
    if (kept(c) && !(out.empty() && (c == '.' || c == '-'))) {
      out += c;
      inRun = false;
    } else {
      changed = true;
      if (!inRun) out += '_';
      inRun = true;
    }
  }
  if (out.empty()) out = "_";
  if (changed || out.size() > kMaxSlugBytes) {
    constexpr std::size_t kHashBytes = 9;  // "-" and 8 hex digits
    if (out.size() > kMaxSlugBytes - kHashBytes) out.resize(kMaxSlugBytes - kHashBytes);
    char hash[kHashBytes + 1];
    std::snprintf(hash, sizeof hash, "-%08x", fnv1a(name));
    out += hash;
  }
  return out;
}

bool isSlug(std::string_view name) {
  return slug(name) == name;
}

bool isSafeStem(std::string_view name) {
  if (name.empty() || name.size() > kMaxStemBytes || name[0] == '.' || name[0] == '-') {
    return false;
  }
  for (const char c : name) {
    if (!kept(c)) return false;
  }
  return true;
}

std::string UniqueStems::claim(const std::string& stem) {
  std::string name = stem;
  for (int n = 2; !taken_.insert(lower(name)).second; ++n) name = stem + "-" + std::to_string(n);
  return name;
}

}  // namespace truelight::files
