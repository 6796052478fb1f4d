#include "truelight/reports/provenance.hpp"

namespace truelight::reports {

void Provenance::set(const std::string& key, const std::string& value) {
  for (auto& [name, text] : entries) {
    if (name == key) {
      text = value;
      return;
    }
  }
  entries.emplace_back(key, value);
}

std::string Provenance::get(const std::string& key) const {
  for (const auto& [name, text] : entries) {
    if (name == key) return text;
  }
  return "";
}

}  // namespace truelight::reports
