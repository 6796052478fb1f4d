#include "output_files.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace truelight::grading::detail {

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void writeFileAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary =
      file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("cannot write " + file.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot write " + file.string() + ": " + ec.message());
  }
}

const char* gradingStyle() {
  return "body{font-family:sans-serif;margin:1.5em;max-width:90em}"
         "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.25em .5em;"
         "vertical-align:top;text-align:left}"
         ".pass{background:#d4f4d4}.fail{background:#f8d0d0}.cannot-judge{background:#e4e4e4}"
         ".not-graded{background:#f4e4c0}td a{color:inherit}"
         "blockquote{margin:.3em 0 .3em 1em;color:#444;font-style:italic}"
         "img{image-rendering:pixelated;border:1px solid #999;margin:2px}"
         ".probe{border-top:1px solid #999;margin-top:1em}";
}

}  // namespace truelight::grading::detail
