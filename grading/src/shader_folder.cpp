#include "truelight/grading/shader_folder.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <tuple>

namespace truelight::grading {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    if (end > start) parts.push_back(path.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

bool ignored(const std::vector<std::string>& parts) {
  return std::any_of(parts.begin(), parts.end(), [](const std::string& p) {
    return p == "__MACOSX" || (!p.empty() && p.front() == '.');
  });
}

bool isBuildOutput(const std::string& name) {
  static const char* const kNames[] = {"build", "builds",  "out", "bin", "obj",
                                       "debug", "release", "x64", "x86"};
  const std::string l = lower(name);
  return std::find(std::begin(kNames), std::end(kNames), l) != std::end(kNames) ||
         l.rfind("cmake-build-", 0) == 0;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Folder {
  std::vector<std::string> parts;                               // the folder's components
  std::map<std::string, std::vector<std::string>> byLowerName;  // file name -> paths
};

std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (const std::string& p : parts) s += (s.empty() ? "" : "/") + p;
  return s;
}

std::string shown(const std::string& folder) {
  return folder.empty() ? "the top folder" : folder;
}

// The rank of a candidate: smaller is preferred (rule 3).
std::tuple<int, std::size_t, int> rankOf(const Folder& f) {
  const bool build = std::any_of(f.parts.begin(), f.parts.end(), isBuildOutput);
  const bool shaders = !f.parts.empty() && lower(f.parts.back()) == "shaders";
  return {build ? 1 : 0, f.parts.size(), shaders ? 0 : 1};
}

}  // namespace

ShaderFolderSearch findShaderFolder(const std::vector<std::string>& paths,
                                    const std::function<std::string(const std::string&)>& read) {
  std::map<std::string, Folder> folders;
  std::size_t glslFiles = 0;
  for (const std::string& path : paths) {
    std::vector<std::string> parts = split(path);
    if (parts.empty() || ignored(parts)) continue;
    const std::string name = parts.back();
    parts.pop_back();
    if (endsWith(lower(name), ".glsl")) ++glslFiles;
    Folder& folder = folders[joined(parts)];
    folder.parts = parts;
    folder.byLowerName[lower(name)].push_back(path);
  }

  ShaderFolderSearch result;
  std::vector<const std::pair<const std::string, Folder>*> candidates;
  std::size_t bestCount = 0;
  std::string bestPartial;
  for (const auto& entry : folders) {
    std::size_t count = 0;
    for (const char* file : kShaderFiles) count += entry.second.byLowerName.count(file);
    if (count == kShaderFiles.size()) candidates.push_back(&entry);
    if (count > bestCount) {
      bestCount = count;
      bestPartial = entry.first;
    }
  }
  if (candidates.empty()) {
    if (bestCount == 0) {
      result.problem = glslFiles == 0 ? "no shader files (*.glsl) in it"
                                      : "no folder holds any of the TP2 shader files "
                                        "(phong, edge, sky: .vs.glsl and .fs.glsl)";
      return result;
    }
    std::string missing;
    for (const char* file : kShaderFiles) {
      if (folders[bestPartial].byLowerName.count(file) == 0)
        missing += std::string(missing.empty() ? "" : ", ") + file;
    }
    result.problem = "no folder holds the six TP2 shader files: " + shown(bestPartial) + " holds " +
                     std::to_string(bestCount) + " of them, missing " + missing;
    return result;
  }

  std::stable_sort(candidates.begin(), candidates.end(), [](const auto* a, const auto* b) {
    return rankOf(a->second) < rankOf(b->second);
  });
  // A folder with two names for one file (Phong.fs.glsl and phong.fs.glsl) is ambiguous itself.
  for (const auto* c : candidates) {
    for (const char* file : kShaderFiles) {
      if (c->second.byLowerName.at(file).size() > 1) {
        result.problem = shown(c->first) + " holds " + file +
                         " under several spellings: " + c->second.byLowerName.at(file)[0] + ", " +
                         c->second.byLowerName.at(file)[1];
        return result;
      }
    }
  }
  const auto sameBytes = [&](const Folder& a, const Folder& b) {
    for (const char* file : kShaderFiles) {
      if (read(a.byLowerName.at(file)[0]) != read(b.byLowerName.at(file)[0])) return false;
    }
    return true;
  };
  const auto& best = *candidates.front();
  std::string note;
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    const auto& other = *candidates[i];
    if (rankOf(other.second) == rankOf(best.second)) {
      if (!sameBytes(best.second, other.second)) {
        result.problem = "two folders hold different TP2 shader sets (" + shown(best.first) +
                         " and " + shown(other.first) + "): keep one in the submission";
        return result;
      }
      note += (note.empty() ? "" : "; ") + shown(other.first) + " holds the same files";
    } else {
      const bool build = std::get<0>(rankOf(other.second)) == 1;
      note += (note.empty() ? "" : "; ") + shown(other.first) + " left aside (" +
              (build && std::get<0>(rankOf(best.second)) == 0 ? "a build output folder"
                                                              : "deeper or not named shaders") +
              ")";
    }
  }
  result.found = true;
  result.chosen.folder = best.first;
  result.chosen.note = note;
  for (const char* file : kShaderFiles) {
    result.chosen.files.emplace_back(file, best.second.byLowerName.at(file)[0]);
  }
  for (const auto& [name, found] : best.second.byLowerName) {
    const std::string& lowerName = name;
    const bool known = std::find_if(kShaderFiles.begin(), kShaderFiles.end(), [&](const char* f) {
                         return lowerName == f;
                       }) != kShaderFiles.end();
    if (known || !endsWith(name, ".glsl") || found.size() != 1) continue;
    const std::string& path = found[0];
    result.chosen.files.emplace_back(path.substr(path.rfind('/') + 1), path);
  }
  return result;
}

}  // namespace truelight::grading
