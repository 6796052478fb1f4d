#include "output_files.hpp"

#include "truelight/files/atomic_file.hpp"
#include "truelight/files/safe_text.hpp"

namespace truelight::grading::detail {

std::string escapeHtml(const std::string& text) {
  return files::escapeMarkup(text);
}

void writeFileAtomically(const std::filesystem::path& file, const std::string& text) {
  files::writeFileAtomically(file, text);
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
