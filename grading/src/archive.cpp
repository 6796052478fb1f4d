#include "truelight/grading/archive.hpp"

#include <zip.h>

#include <sys/stat.h>

#include <algorithm>
#include <set>
#include <utility>

namespace truelight::grading {

struct ZipArchive::Handle {
  zip_t* zip = nullptr;
  ~Handle() {
    if (zip != nullptr) zip_discard(zip);
  }
};

namespace {

std::string libzipMessage(zip_error_t* error) {
  const char* text = zip_error_strerror(error);
  return text != nullptr ? text : "unknown libzip error";
}

// Opens a libzip source as a read-only archive with its consistency checks on; takes the source.
zip_t* openSource(zip_source_t* source, zip_error_t* error, const std::string& label) {
  if (source == nullptr) {
    const std::string message = libzipMessage(error);
    zip_error_fini(error);
    throw ArchiveError(label + ": cannot be read: " + message);
  }
  zip_t* zip = zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, error);
  if (zip == nullptr) {
    zip_source_free(source);
    const std::string message = libzipMessage(error);
    zip_error_fini(error);
    throw ArchiveError(label + ": not a readable zip archive: " + message);
  }
  zip_error_fini(error);
  return zip;
}

std::string sizeText(std::uint64_t bytes) {
  if (bytes >= (std::uint64_t{1} << 20)) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (std::uint64_t{1} << 10)) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

bool isDriveLetter(std::string_view part) {
  return part.size() >= 2 && part[1] == ':' &&
         ((part[0] >= 'a' && part[0] <= 'z') || (part[0] >= 'A' && part[0] <= 'Z'));
}

double ratioOf(std::uint64_t size, std::uint64_t compressed) {
  return static_cast<double>(size) / static_cast<double>(std::max<std::uint64_t>(1, compressed));
}

}  // namespace

std::string normalizeEntryName(std::string_view raw, std::string& problem) {
  problem.clear();
  if (raw.empty()) {
    problem = "an empty name";
    return {};
  }
  for (const char c : raw) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      problem = "a control character in the name";
      return {};
    }
  }
  std::string name(raw);
  std::replace(name.begin(), name.end(), '\\', '/');
  if (name.front() == '/') {
    problem = "an absolute path";
    return {};
  }
  while (name.rfind("./", 0) == 0) name.erase(0, 2);
  const bool directory = !name.empty() && name.back() == '/';
  std::string_view rest(name);
  if (directory) rest.remove_suffix(1);
  if (rest.empty()) {
    problem = "a name with no file in it";
    return {};
  }
  std::size_t start = 0;
  while (start <= rest.size()) {
    const std::size_t end = std::min(rest.find('/', start), rest.size());
    const std::string_view part = rest.substr(start, end - start);
    if (part.empty()) {
      problem = "an empty path component";
      return {};
    }
    if (part == "..") {
      problem = "a '..' component (it would leave the extraction folder)";
      return {};
    }
    if (part == ".") {
      problem = "a '.' component";
      return {};
    }
    if (start == 0 && isDriveLetter(part)) {
      problem = "a drive letter (an absolute Windows path)";
      return {};
    }
    start = end + 1;
  }
  return name;
}

ZipArchive::ZipArchive(zip_t* zip, std::string label, const ArchiveLimits& limits)
    : handle_(std::make_unique<Handle>()), label_(std::move(label)), limits_(limits) {
  handle_->zip = zip;
  checkEntries();
}

ZipArchive::ZipArchive(ZipArchive&&) noexcept = default;
ZipArchive& ZipArchive::operator=(ZipArchive&&) noexcept = default;
ZipArchive::~ZipArchive() = default;

ZipArchive ZipArchive::openFile(const std::filesystem::path& file, const ArchiveLimits& limits) {
  const std::string label = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::is_regular_file(status)) {
    throw ArchiveError(label + ": no such file");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec) throw ArchiveError(label + ": cannot be read: " + ec.message());
  if (bytes > limits.maxArchiveBytes) {
    throw ArchiveError(label + ": " + sizeText(bytes) + ", over the limit of " +
                       sizeText(limits.maxArchiveBytes) + " for an archive");
  }
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_file_create(label.c_str(), 0, -1, &error);
  return ZipArchive(openSource(source, &error, label), label, limits);
}

ZipArchive ZipArchive::openMemory(std::string_view bytes, const std::string& label,
                                  const ArchiveLimits& limits) {
  if (bytes.size() > limits.maxArchiveBytes) {
    throw ArchiveError(label + ": " + sizeText(bytes.size()) + ", over the limit of " +
                       sizeText(limits.maxArchiveBytes) + " for an archive");
  }
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  return ZipArchive(openSource(source, &error, label), label, limits);
}

void ZipArchive::checkEntries() {
  zip_t* zip = handle_->zip;
  const zip_int64_t count = zip_get_num_entries(zip, 0);
  if (count < 0) throw ArchiveError(label_ + ": cannot list its entries");
  if (static_cast<std::uint64_t>(count) > limits_.maxEntries) {
    throw ArchiveError(label_ + ": " + std::to_string(count) + " entries, over the limit of " +
                       std::to_string(limits_.maxEntries));
  }
  std::set<std::string> seen;
  std::uint64_t declaredTotal = 0;
  for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(zip, i, 0, &st) != 0 || (st.valid & ZIP_STAT_NAME) == 0) {
      throw ArchiveError(label_ + ": entry #" + std::to_string(i) +
                         ": cannot be read: " + zip_strerror(zip));
    }
    const std::string raw = st.name;
    const auto refuse = [&](const std::string& problem) {
      throw ArchiveError(label_ + ": entry " + raw + ": " + problem);
    };
    std::string problem;
    ArchiveEntry entry;
    entry.index = i;
    entry.name = normalizeEntryName(raw, problem);
    if (!problem.empty()) refuse(problem + "; refused");
    entry.directory = entry.name.back() == '/';
    entry.size = (st.valid & ZIP_STAT_SIZE) != 0 ? st.size : 0;
    entry.compressedSize = (st.valid & ZIP_STAT_COMP_SIZE) != 0 ? st.comp_size : 0;
    if (!seen.insert(entry.name).second) refuse("appears twice in the archive; refused");
    if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) != 0 && st.encryption_method != ZIP_EM_NONE) {
      refuse("is encrypted; refused (hand in an archive without a password)");
    }
    zip_uint8_t system = 0;
    zip_uint32_t attributes = 0;
    if (zip_file_get_external_attributes(zip, i, 0, &system, &attributes) == 0 &&
        system == ZIP_OPSYS_UNIX) {
      const unsigned mode = attributes >> 16;
      if (S_ISLNK(mode)) refuse("is a symbolic link; refused");
      // Many writers store permission bits alone (Python's zipfile: 0600); only a stated type
      // other than a file or a folder (a device, a FIFO) is refused.
      if ((mode & S_IFMT) != 0 && !S_ISREG(mode) && !S_ISDIR(mode)) {
        refuse("is not a plain file; refused");
      }
    }
    if (entry.size > limits_.maxDeclaredEntryBytes) {
      refuse("declares " + sizeText(entry.size) + ", over the limit of " +
             sizeText(limits_.maxDeclaredEntryBytes) + " for an entry");
    }
    if (entry.size >= limits_.ratioFloorBytes &&
        ratioOf(entry.size, entry.compressedSize) > limits_.maxDeclaredRatio) {
      refuse("declares " + sizeText(entry.size) + " from " + sizeText(entry.compressedSize) +
             " compressed, a ratio only a zip bomb has; refused");
    }
    declaredTotal += entry.size;
    if (declaredTotal > limits_.maxDeclaredTotalBytes) {
      refuse("brings the declared total to over " + sizeText(limits_.maxDeclaredTotalBytes) +
             "; refused");
    }
    entries_.push_back(std::move(entry));
  }
}

std::string ZipArchive::read(const ArchiveEntry& entry) {
  const auto refuse = [&](const std::string& problem) {
    throw ArchiveError(label_ + ": entry " + entry.name + ": " + problem);
  };
  if (entry.directory) refuse("is a folder, not a file");
  if (entry.size > limits_.maxReadEntryBytes) {
    refuse("declares " + sizeText(entry.size) + ", over the limit of " +
           sizeText(limits_.maxReadEntryBytes) + " for a file grading reads");
  }
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(handle_->zip, entry.index, 0, &st) != 0) refuse("cannot be read");
  if ((st.valid & ZIP_STAT_COMP_METHOD) != 0 &&
      !zip_compression_method_supported(st.comp_method, 0)) {
    refuse("uses compression method " + std::to_string(st.comp_method) +
           ", which this build cannot decompress");
  }
  zip_file_t* file = zip_fopen_index(handle_->zip, entry.index, 0);
  if (file == nullptr) refuse(std::string("cannot be opened: ") + zip_strerror(handle_->zip));
  std::string out;
  char buffer[16384];
  for (;;) {
    const zip_int64_t n = zip_fread(file, buffer, sizeof buffer);
    if (n < 0) {
      const std::string message = zip_file_strerror(file);
      zip_fclose(file);
      refuse("corrupt data: " + message);
    }
    if (n == 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
    const bool overEntry = out.size() > limits_.maxReadEntryBytes;
    const bool overTotal = bytesRead_ + out.size() > limits_.maxReadTotalBytes;
    const bool overRatio = out.size() >= limits_.readRatioFloorBytes &&
                           ratioOf(out.size(), entry.compressedSize) > limits_.maxReadRatio;
    if (overEntry || overTotal || overRatio) {
      zip_fclose(file);
      if (overEntry) {
        refuse("decompresses to over " + sizeText(limits_.maxReadEntryBytes) + " (it declares " +
               sizeText(entry.size) + "); refused");
      }
      if (overTotal) {
        refuse("takes the files read to over " + sizeText(limits_.maxReadTotalBytes) + "; refused");
      }
      refuse("decompresses over " + std::to_string(static_cast<int>(limits_.maxReadRatio)) +
             " times its compressed size; refused");
    }
  }
  if (zip_fclose(file) != 0) refuse("corrupt data (its checksum does not match)");
  if (out.size() != entry.size) {
    refuse("holds " + std::to_string(out.size()) + " bytes but declares " +
           std::to_string(entry.size));
  }
  bytesRead_ += out.size();
  return out;
}

}  // namespace truelight::grading
