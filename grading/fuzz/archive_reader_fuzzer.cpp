// libFuzzer target for the archive reader and the shader-folder rule: any input may be refused
// with an ArchiveError; any other exception, a crash, a hang, a leak or a sanitizer report is a
// bug. Built only with TRUELIGHT_FUZZ=ON and clang; docs/GRADING.md gives the command.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "truelight/grading/archive.hpp"
#include "truelight/grading/shader_folder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace truelight::grading;
  ArchiveLimits limits;
  // Small enough that one input cannot spend its time inflating megabytes.
  limits.maxArchiveBytes = std::uint64_t{1} << 20;
  limits.maxReadEntryBytes = std::uint64_t{256} << 10;
  limits.maxReadTotalBytes = std::uint64_t{1} << 20;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    ZipArchive archive = ZipArchive::openMemory(bytes, "fuzz.zip", limits);
    std::vector<std::string> files;
    std::map<std::string, ArchiveEntry> byName;
    for (const ArchiveEntry& entry : archive.entries()) {
      if (entry.directory) continue;
      files.push_back(entry.name);
      byName.emplace(entry.name, entry);
    }
    const auto read = [&](const std::string& name) { return archive.read(byName.at(name)); };
    const ShaderFolderSearch search = findShaderFolder(files, read);
    if (search.found) {
      for (const auto& file : search.chosen.files) read(file.second);
    }
    // Every entry read once more: what an archive that passed the checks may hold.
    for (const ArchiveEntry& entry : archive.entries()) {
      if (!entry.directory && entry.size <= limits.maxReadEntryBytes) archive.read(entry);
    }
  } catch (const ArchiveError&) {
  }
  return 0;
}
