// What a report was made from, so that it can be reproduced from what it says: truelight's
// version and commit, the command line, the files read and their hashes, the GL driver, Embree,
// the date and the host (docs/REPORTS.md lists the keys). Plain data, filled by the commands
// (apps/provenance.hpp) and by the render (the GL strings): the renderers never see reports.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace truelight::reports {

struct Provenance {
  // (key, value) in the order added; keys are dotted names ("scene.sha256").
  std::vector<std::pair<std::string, std::string>> entries;

  // Adds or replaces `key`.
  void set(const std::string& key, const std::string& value);
  // The value of `key`, "" where it has none.
  std::string get(const std::string& key) const;
};

}  // namespace truelight::reports
