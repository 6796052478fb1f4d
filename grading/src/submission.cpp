#include "truelight/grading/submission.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "truelight/grading/shader_folder.hpp"

namespace truelight::grading {

namespace {

std::string safeName(const std::string& raw) {
  std::string name;
  for (const char c : raw) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-';
    name += plain ? c : '_';
  }
  while (!name.empty() && name.front() == '.') name.front() = '_';
  return name.empty() ? "submission" : name;
}

bool isZip(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".zip";
}

// The files of a folder tree, relative, without following links; bounded like an archive.
std::vector<std::string> listTree(const std::filesystem::path& root, const std::string& label,
                                  const ArchiveLimits& limits) {
  std::vector<std::string> files;
  std::error_code ec;
  auto it = std::filesystem::recursive_directory_iterator(
      root, std::filesystem::directory_options::skip_permission_denied, ec);
  if (ec) throw SubmissionError(label + ": cannot be read: " + ec.message());
  std::uint64_t seen = 0;
  for (; it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) throw SubmissionError(label + ": cannot be read: " + ec.message());
    if (++seen > limits.maxEntries) {
      throw SubmissionError(label + ": more than " + std::to_string(limits.maxEntries) +
                            " files and folders; refused");
    }
    if (it.depth() > 32) {
      it.disable_recursion_pending();
      continue;
    }
    const std::filesystem::file_status status = it->symlink_status(ec);
    if (ec || !std::filesystem::is_regular_file(status)) continue;
    files.push_back(std::filesystem::relative(it->path(), root, ec).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string readBounded(const std::filesystem::path& file, const std::string& label,
                        const ArchiveLimits& limits) {
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(file, ec);
  if (ec || !std::filesystem::is_regular_file(status)) {
    throw SubmissionError(label + ": " + file.string() + " is not a plain file");
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size > limits.maxReadEntryBytes) {
    throw SubmissionError(label + ": " + file.string() + " is over the limit of " +
                          std::to_string(limits.maxReadEntryBytes >> 10) + " KiB for a shader");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in.good() && !in.eof()) throw SubmissionError(label + ": cannot read " + file.string());
  return bytes.str();
}

void writeFile(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw SubmissionError("cannot write " + file.string());
}

PreparedSubmission copyChosen(const ShaderFolderSearch& search, const std::string& label,
                              const std::filesystem::path& workDir,
                              const std::function<std::string(const std::string&)>& read) {
  if (!search.found) throw SubmissionError(label + ": " + search.problem);
  PreparedSubmission prepared;
  prepared.shaderDir = workDir / "shaders";
  std::filesystem::create_directories(prepared.shaderDir);
  for (const auto& [name, path] : search.chosen.files) {
    writeFile(prepared.shaderDir / name, read(path));
  }
  prepared.folder = search.chosen.folder;
  prepared.note = search.chosen.note;
  return prepared;
}

}  // namespace

std::vector<SubmissionInput> listSubmissions(const std::vector<std::string>& arguments) {
  std::vector<SubmissionInput> inputs;
  std::set<std::filesystem::path> paths;
  for (const std::string& argument : arguments) {
    const std::filesystem::path path(argument);
    std::error_code ec;
    const bool folder = std::filesystem::is_directory(path, ec);
    const bool zip = !folder && std::filesystem::is_regular_file(path, ec) && isZip(path);
    if (!folder && !zip) {
      throw SubmissionError(argument + ": not a folder nor a .zip file");
    }
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
    if (!paths.insert(ec ? path : canonical).second) continue;  // named twice: graded once
    std::filesystem::path named = path;
    if (named.filename().empty()) named = named.parent_path();
    const std::string stem = zip ? named.stem().string() : named.filename().string();
    inputs.push_back({safeName(stem), path, zip});
  }
  std::sort(inputs.begin(), inputs.end(), [](const SubmissionInput& a, const SubmissionInput& b) {
    return a.name != b.name ? a.name < b.name : a.path < b.path;
  });
  std::map<std::string, int> used;
  for (const SubmissionInput& input : inputs) ++used[input.name];
  std::map<std::string, int> counter;
  for (SubmissionInput& input : inputs) {
    if (used[input.name] < 2) continue;
    const int n = ++counter[input.name];
    if (n > 1) input.name += "-" + std::to_string(n);
  }
  return inputs;
}

bool parseShard(const std::string& text, int& k, int& n) {
  std::istringstream in(text);
  char slash = 0, rest = 0;
  return static_cast<bool>(in >> k >> slash >> n) && slash == '/' && !(in >> rest) && n >= 1 &&
         k >= 1 && k <= n;
}

std::vector<SubmissionInput> shardOf(const std::vector<SubmissionInput>& all, int k, int n) {
  std::vector<SubmissionInput> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(n)) == k - 1) out.push_back(all[i]);
  }
  return out;
}

PreparedSubmission prepareSubmission(const SubmissionInput& input,
                                     const std::filesystem::path& workDir,
                                     const ArchiveLimits& limits) {
  const std::string label = input.path.string();
  try {
    if (!input.archive) {
      const std::vector<std::string> files = listTree(input.path, label, limits);
      std::uint64_t total = 0;
      const auto read = [&](const std::string& relative) {
        std::string bytes = readBounded(input.path / relative, label, limits);
        total += bytes.size();
        if (total > limits.maxReadTotalBytes) {
          throw SubmissionError(label + ": the shader files read are over the limit of " +
                                std::to_string(limits.maxReadTotalBytes >> 20) + " MiB");
        }
        return bytes;
      };
      return copyChosen(findShaderFolder(files, read), label, workDir, read);
    }
    ZipArchive archive = ZipArchive::openFile(input.path, limits);
    std::vector<std::string> files;
    std::map<std::string, ArchiveEntry> byName;
    for (const ArchiveEntry& entry : archive.entries()) {
      if (entry.directory) continue;
      files.push_back(entry.name);
      byName.emplace(entry.name, entry);
    }
    std::map<std::string, std::string> readOnce;
    const auto read = [&](const std::string& name) {
      auto it = readOnce.find(name);
      if (it == readOnce.end()) it = readOnce.emplace(name, archive.read(byName.at(name))).first;
      return it->second;
    };
    return copyChosen(findShaderFolder(files, read), label, workDir, read);
  } catch (const ArchiveError& e) {
    throw SubmissionError(e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    throw SubmissionError(label + ": " + e.what());
  }
}

}  // namespace truelight::grading
