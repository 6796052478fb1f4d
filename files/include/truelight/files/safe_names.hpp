// File names made from names truelight does not choose (a scene's, a variant's, a camera's, an
// input file's): the rule of docs/SECURITY.md, "Output file names".
//
// slug(name): the ASCII letters, digits, '-', '_' and '.' of `name` are kept; every other byte
// (a '/', a NUL, a control character, a space, any byte of a non-ASCII character), and each run
// of them, becomes one '_'; a '.' or '-' in first place becomes '_' (no hidden file, nothing
// that reads as an option). Where anything was changed, or the name is longer than kMaxSlugBytes,
// the result keeps its first kMaxSlugBytes - 9 bytes and '-' and 8 hex digits of a hash (FNV-1a)
// of the whole name follow, so that names that differ keep different slugs, the same in every
// run. The empty name is "_-811c9dc5". A slug is never empty, never "." or "..", never holds a
// '/', is at most kMaxSlugBytes bytes, and is its own slug.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <string_view>

namespace truelight::files {

inline constexpr std::size_t kMaxSlugBytes = 64;

std::string slug(std::string_view name);

// Whether `name` is its own slug (a name that may be used as it is).
bool isSlug(std::string_view name);

// A file stem made of slugs (joined by '-', with a "-2" suffix...): at most kMaxStemBytes bytes,
// the bytes a slug keeps only, not starting with '.' or '-'. With an extension of up to 40
// bytes it stays within any file system's 255.
inline constexpr std::size_t kMaxStemBytes = 210;
bool isSafeStem(std::string_view name);

// Stems that are unique in one output folder: the first claim of a stem returns it; a later
// claim of the same stem, compared without case (as a case-insensitive file system would),
// returns it with "-2", then "-3"...
class UniqueStems {
 public:
  std::string claim(const std::string& stem);

 private:
  std::set<std::string> taken_;  // lower case
};

}  // namespace truelight::files
