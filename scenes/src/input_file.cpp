#include "truelight/scenes/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <string_view>

#include "truelight/files/bounded_read.hpp"
#include "truelight/scenes/limits.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {

std::string readInputFile(const std::filesystem::path& file, const InputFileRules& rules) {
  files::RegularFileRead r = files::readRegularFile(file, rules.maxBytes);
  using Outcome = files::RegularFileRead::Outcome;
  switch (r.outcome) {
    case Outcome::kRead:
      return std::move(r.content);
    case Outcome::kCannotOpen:
      if (r.error == ENOENT || r.error == ENOTDIR) {
        throw InputFileError(file, "no such " + rules.kind + " file");
      }
      throw InputFileError(file,
                           "cannot open the " + rules.kind + " file: " + std::strerror(r.error));
    case Outcome::kCannotRead:
      throw InputFileError(file,
                           "cannot read the " + rules.kind + " file: " + std::strerror(r.error));
    case Outcome::kNotRegular: {
      const bool vowel = !rules.kind.empty() &&
                         std::string_view("aeiou").find(rules.kind[0]) != std::string_view::npos;
      throw InputFileError(file, "is " + r.type + ", not " + (vowel ? "an " : "a ") + rules.kind +
                                     " file (only regular files are read)");
    }
    case Outcome::kTooLarge:
      break;
  }
  const std::string size = (r.grew ? "more than " : "") + byteCountText(r.size);
  throw InputFileError(file, "is " + size + ", over the limit of " + byteCountText(rules.maxBytes) +
                                 " for " + rules.kind + " files (" + rules.limitVariable +
                                 " raises it)");
}

}  // namespace truelight::scenes
