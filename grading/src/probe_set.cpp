#include "truelight/grading/probe_set.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "truelight/data_dir/data_dir.hpp"
#include "truelight/grading/criteria.hpp"

namespace truelight::grading {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& where,
                       const std::string& problem) {
  throw ProbeSetError(file.string() + ": " + where + ": " + problem);
}

std::string stringAt(const json& j, const char* key, const std::filesystem::path& file,
                     const std::string& where, bool required) {
  if (!j.contains(key)) {
    if (required) fail(file, where, std::string("missing \"") + key + "\"");
    return {};
  }
  if (!j.at(key).is_string()) fail(file, where + "/" + key, "expected a string");
  return j.at(key).get<std::string>();
}

std::vector<std::string> idsAt(const json& j, const char* key, const std::filesystem::path& file,
                               const std::string& where) {
  std::vector<std::string> out;
  if (!j.contains(key)) return out;
  if (!j.at(key).is_array()) fail(file, where + "/" + key, "expected an array of criterion ids");
  for (std::size_t i = 0; i < j.at(key).size(); ++i) {
    const json& id = j.at(key)[i];
    const std::string at = where + "/" + key + "/" + std::to_string(i);
    if (!id.is_string()) fail(file, at, "expected a criterion id");
    if (findCriterion(id.get<std::string>()) == nullptr) {
      fail(file, at, "unknown criterion '" + id.get<std::string>() + "'");
    }
    out.push_back(id.get<std::string>());
  }
  return out;
}

bool plainName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

}  // namespace

bool Probe::shows(const std::string& id) const {
  return std::find(judges.begin(), judges.end(), id) != judges.end() ||
         std::find(alsoShows.begin(), alsoShows.end(), id) != alsoShows.end();
}

std::filesystem::path defaultProbeSetFile() {
  return data_dir::dataDir() / "scenes/probes/probes.json";
}

ProbeSet loadProbeSet(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ProbeSetError(file.string() + ": cannot be read");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ProbeSetError(file.string() + ": not JSON: " + e.what());
  }
  if (!j.is_object()) fail(file, "/", "expected an object");
  if (stringAt(j, "format", file, "", true) != "truelight-probes/1") {
    fail(file, "/format", "expected \"truelight-probes/1\"");
  }
  ProbeSet set;
  set.file = file;
  const std::filesystem::path dir = file.parent_path();
  set.size = stringAt(j, "size", file, "", true);
  set.thresholds = dir / stringAt(j, "thresholds", file, "", true);
  if (!std::filesystem::is_regular_file(set.thresholds)) {
    fail(file, "/thresholds", "no such file " + set.thresholds.string());
  }
  if (!j.contains("probes") || !j.at("probes").is_array() || j.at("probes").empty()) {
    fail(file, "/probes", "expected a non-empty array");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < j.at("probes").size(); ++i) {
    const json& p = j.at("probes")[i];
    const std::string where = "/probes/" + std::to_string(i);
    if (!p.is_object()) fail(file, where, "expected an object");
    for (const auto& item : p.items()) {
      static const std::set<std::string> kKeys = {"name",   "scene",     "variant", "camera",
                                                  "judges", "alsoShows", "isolates"};
      if (kKeys.count(item.key()) == 0) fail(file, where + "/" + item.key(), "unknown key");
    }
    Probe probe;
    probe.name = stringAt(p, "name", file, where, true);
    if (!plainName(probe.name)) fail(file, where + "/name", "use a-z, 0-9 and '-' only");
    if (!names.insert(probe.name).second) fail(file, where + "/name", "a duplicate name");
    probe.scene = dir / stringAt(p, "scene", file, where, true);
    if (!std::filesystem::is_regular_file(probe.scene)) {
      fail(file, where + "/scene", "no such file " + probe.scene.string());
    }
    if (p.contains("variant")) probe.variant = stringAt(p, "variant", file, where, true);
    probe.camera = stringAt(p, "camera", file, where, false);
    probe.judges = idsAt(p, "judges", file, where);
    probe.alsoShows = idsAt(p, "alsoShows", file, where);
    probe.isolates = stringAt(p, "isolates", file, where, true);
    set.probes.push_back(std::move(probe));
  }
  return set;
}

}  // namespace truelight::grading
