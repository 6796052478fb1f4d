#include "zip_writer.hpp"

#include <zip.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "truelight/grading/shader_folder.hpp"

namespace truelight::grading::testing {

void writeZip(const std::filesystem::path& file, const std::vector<ZipEntrySpec>& entries) {
  int error = 0;
  zip_t* zip = zip_open(file.string().c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (zip == nullptr) throw std::runtime_error("zip_open " + file.string());
  for (const ZipEntrySpec& e : entries) {
    zip_int64_t index = -1;
    if (e.directory) {
      index = zip_dir_add(zip, e.name.c_str(), ZIP_FL_ENC_UTF_8);
    } else {
      zip_source_t* source = zip_source_buffer(zip, e.bytes.data(), e.bytes.size(), 0);
      index = zip_file_add(zip, e.name.c_str(), source, ZIP_FL_ENC_UTF_8);
      if (index < 0) zip_source_free(source);
    }
    if (index < 0) throw std::runtime_error("zip add " + e.name + ": " + zip_strerror(zip));
    const auto i = static_cast<zip_uint64_t>(index);
    if (e.unixMode != 0 &&
        zip_file_set_external_attributes(zip, i, 0, ZIP_OPSYS_UNIX, e.unixMode << 16) != 0) {
      throw std::runtime_error("zip attributes " + e.name);
    }
    if (!e.directory &&
        zip_set_file_compression(zip, i, e.store ? ZIP_CM_STORE : ZIP_CM_DEFLATE, 9) != 0) {
      throw std::runtime_error("zip compression " + e.name);
    }
    if (e.encrypt && zip_file_set_encryption(zip, i, ZIP_EM_AES_256, "secret") != 0) {
      throw std::runtime_error("zip encryption " + e.name + ": " + zip_strerror(zip));
    }
  }
  if (zip_close(zip) != 0) {
    const std::string message = zip_strerror(zip);
    zip_discard(zip);
    throw std::runtime_error("zip_close " + file.string() + ": " + message);
  }
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<ZipEntrySpec> projectShaders(const std::string& folder) {
  std::vector<ZipEntrySpec> out;
  const std::filesystem::path dir =
      std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "raster_gl/shaders";
  for (const char* name : kShaderFiles) {
    out.push_back({(folder.empty() ? "" : folder + "/") + name, readFile(dir / name)});
  }
  return out;
}

}  // namespace truelight::grading::testing
