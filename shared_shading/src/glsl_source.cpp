#include "truelight/shading/glsl_source.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>

#include "truelight/data_dir/data_dir.hpp"

namespace truelight::shading {

namespace {

std::string formatLocation(const std::filesystem::path& file, int line) {
  return line > 0 ? file.string() + ":" + std::to_string(line) : file.string();
}

std::vector<std::string> splitLines(std::string_view text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(start, end - start));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

// What a line holds outside comments: nothing, code, or a preprocessor directive (its name,
// "include", "version"..., and what follows it). Updates inBlockComment for the next line.
struct ScannedLine {
  bool hasCode = false;
  bool isDirective = false;
  std::string name;
  std::string rest;
};

ScannedLine scanLine(const std::string& line, bool& inBlockComment) {
  bool startsInComment = inBlockComment;
  size_t firstCode = std::string::npos;
  for (size_t i = 0; i < line.size(); ++i) {
    if (inBlockComment) {
      if (line.compare(i, 2, "*/") == 0) {
        inBlockComment = false;
        ++i;
      }
    } else if (line.compare(i, 2, "//") == 0) {
      break;
    } else if (line.compare(i, 2, "/*") == 0) {
      inBlockComment = true;
      ++i;
    } else if (line[i] != ' ' && line[i] != '\t' && firstCode == std::string::npos) {
      firstCode = i;
    }
  }
  ScannedLine scanned;
  scanned.hasCode = firstCode != std::string::npos;
  // A directive is a line whose first character, outside comments, is '#'.
  if (startsInComment || !scanned.hasCode || line[firstCode] != '#') return scanned;
  scanned.isDirective = true;
  size_t nameStart = line.find_first_not_of(" \t", firstCode + 1);
  if (nameStart == std::string::npos) return scanned;
  size_t nameEnd = nameStart;
  while (nameEnd < line.size() && std::isalpha(static_cast<unsigned char>(line[nameEnd]))) {
    ++nameEnd;
  }
  scanned.name = line.substr(nameStart, nameEnd - nameStart);
  scanned.rest = line.substr(nameEnd);
  return scanned;
}

// The quoted path of `#include "path"`; throws on anything else.
std::string includedPath(const std::string& rest, const std::filesystem::path& file, int line) {
  size_t open = rest.find_first_not_of(" \t");
  if (open == std::string::npos || rest[open] != '"') {
    throw GlslSourceError(file, line, "#include needs a quoted path: #include \"path\"");
  }
  size_t close = rest.find('"', open + 1);
  if (close == std::string::npos) {
    throw GlslSourceError(file, line, "#include path is missing its closing quote");
  }
  if (close == open + 1) throw GlslSourceError(file, line, "#include path is empty");
  size_t after = rest.find_first_not_of(" \t", close + 1);
  if (after != std::string::npos && rest.compare(after, 2, "//") != 0 &&
      rest.compare(after, 2, "/*") != 0) {
    throw GlslSourceError(file, line, "unexpected text after #include \"path\"");
  }
  return rest.substr(open + 1, close - open - 1);
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

class Flattener {
 public:
  explicit Flattener(std::span<const std::filesystem::path> includeDirs)
      : includeDirs_(includeDirs.begin(), includeDirs.end()) {}

  GlslSource run(std::string_view rootText, const std::filesystem::path& rootName) {
    std::filesystem::path root = std::filesystem::weakly_canonical(rootName);
    source_.files.push_back(rootName);
    included_.push_back(root);
    stack_.push_back(root);
    emitFile(rootText, rootName, 0, /*isRoot=*/true);
    return std::move(source_);
  }

 private:
  void emitFile(std::string_view text, const std::filesystem::path& name, int number, bool isRoot) {
    std::vector<std::string> lines = splitLines(text);
    bool inBlockComment = false;
    if (!isRoot) emit("#line 1 " + std::to_string(number));
    for (size_t i = 0; i < lines.size(); ++i) {
      int lineNumber = static_cast<int>(i) + 1;
      ScannedLine scanned = scanLine(lines[i], inBlockComment);
      if (scanned.isDirective && scanned.name == "version") {
        if (!isRoot) throw GlslSourceError(name, lineNumber, "#version in an included file");
        if (sawCode_) throw GlslSourceError(name, lineNumber, "#version must come first");
        sawVersion_ = true;
        emit(lines[i]);
        emit("#line " + std::to_string(lineNumber + 1) + " " + std::to_string(number));
        continue;
      }
      if (scanned.hasCode) {
        if (isRoot && !sawVersion_) {
          throw GlslSourceError(name, lineNumber, "the shader must start with #version");
        }
        sawCode_ = true;
      }
      if (scanned.isDirective && scanned.name == "include") {
        std::string path = includedPath(scanned.rest, name, lineNumber);
        if (include(path, name, lineNumber)) {
          emit("#line " + std::to_string(lineNumber + 1) + " " + std::to_string(number));
        } else {
          emit("");
        }
      } else if (scanned.isDirective && scanned.name == "pragma" && isPragmaOnce(scanned.rest)) {
        emit("");  // every file is included once anyway
      } else {
        emit(lines[i]);
      }
    }
    if (isRoot && !sawVersion_) {
      throw GlslSourceError(name, 0, "the shader must start with #version");
    }
  }

  static bool isPragmaOnce(const std::string& rest) {
    size_t first = rest.find_first_not_of(" \t");
    size_t last = rest.find_last_not_of(" \t");
    return first != std::string::npos && rest.substr(first, last - first + 1) == "once";
  }

  // Emits `path` unless it was included before; false when nothing was emitted.
  bool include(const std::string& path, const std::filesystem::path& from, int line) {
    std::filesystem::path found = resolve(path, from, line);
    std::filesystem::path canonical = std::filesystem::weakly_canonical(found);
    if (std::find(stack_.begin(), stack_.end(), canonical) != stack_.end()) {
      std::string chain;
      for (const std::filesystem::path& f : stack_) chain += f.filename().string() + " -> ";
      throw GlslSourceError(from, line, "include cycle: " + chain + canonical.filename().string());
    }
    if (std::find(included_.begin(), included_.end(), canonical) != included_.end()) {
      return false;
    }
    std::ifstream probe(found);
    if (!probe) throw GlslSourceError(from, line, "cannot read \"" + found.string() + "\"");
    int number = static_cast<int>(source_.files.size());
    source_.files.push_back(found);
    included_.push_back(canonical);
    stack_.push_back(canonical);
    emitFile(readFile(found), found, number, /*isRoot=*/false);
    stack_.pop_back();
    return true;
  }

  std::filesystem::path resolve(const std::string& path, const std::filesystem::path& from,
                                int line) const {
    std::vector<std::filesystem::path> candidates;
    candidates.push_back(from.parent_path() / path);
    for (const std::filesystem::path& dir : includeDirs_) candidates.push_back(dir / path);
    std::string searched;
    for (const std::filesystem::path& candidate : candidates) {
      std::error_code error;
      if (std::filesystem::is_regular_file(candidate, error)) return candidate;
      searched += (searched.empty() ? "" : ", ") + candidate.parent_path().string();
    }
    throw GlslSourceError(from, line,
                          "cannot find include \"" + path + "\" (searched " + searched + ")");
  }

  void emit(const std::string& line) {
    source_.text += line;
    source_.text += '\n';
  }

  std::vector<std::filesystem::path> includeDirs_;
  GlslSource source_;
  std::vector<std::filesystem::path> included_;  // canonical paths, every file emitted
  std::vector<std::filesystem::path> stack_;     // canonical paths, the includes being emitted
  bool sawVersion_ = false;
  bool sawCode_ = false;  // code (not comments, not blank) before or after #version
};

}  // namespace

GlslSourceError::GlslSourceError(std::filesystem::path file, int line, const std::string& problem)
    : std::runtime_error(formatLocation(file, line) + ": " + problem),
      file_(std::move(file)),
      line_(line) {}

std::string GlslSource::location(int sourceString, int line) const {
  if (sourceString < 0 || sourceString >= static_cast<int>(files.size())) {
    return "string " + std::to_string(sourceString) + ":" + std::to_string(line);
  }
  return formatLocation(files[static_cast<size_t>(sourceString)], line);
}

std::string GlslSource::mapDriverLog(std::string_view log) const {
  // Mesa "0:12(5): error", NVIDIA "0(12) : error", AMD and glslang "ERROR: 0:12: ...".
  static const std::regex kMesa(R"(^(\d+):(\d+)\(\d+\))");
  static const std::regex kNvidia(R"(^(\d+)\((\d+)\))");
  static const std::regex kPrefixed(R"(^((?:ERROR|WARNING): )(\d+):(\d+))");
  std::string mapped;
  for (const std::string& line : splitLines(log)) {
    std::smatch match;
    if (std::regex_search(line, match, kMesa) || std::regex_search(line, match, kNvidia)) {
      mapped += location(std::stoi(match[1]), std::stoi(match[2])) + match.suffix().str();
    } else if (std::regex_search(line, match, kPrefixed)) {
      mapped += match[1].str() + location(std::stoi(match[2]), std::stoi(match[3])) +
                match.suffix().str();
    } else {
      mapped += line;
    }
    mapped += '\n';
  }
  return mapped;
}

GlslSource loadGlslFile(const std::filesystem::path& file,
                        std::span<const std::filesystem::path> includeDirs) {
  std::ifstream probe(file);
  if (!probe) throw GlslSourceError(file, 0, "cannot read the shader file");
  return Flattener(includeDirs).run(readFile(file), file);
}

GlslSource preprocessGlsl(std::string_view text, const std::filesystem::path& name,
                          std::span<const std::filesystem::path> includeDirs) {
  return Flattener(includeDirs).run(text, name);
}

std::filesystem::path shadingGlslDir() {
  return data_dir::dataDir() / "shared_shading/glsl";
}

}  // namespace truelight::shading
