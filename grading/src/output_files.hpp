// Small helpers the report writers share: HTML escaping and files written whole or not at all.
#pragma once

#include <filesystem>
#include <string>

namespace truelight::grading::detail {

// files::escapeMarkup: names from strangers' archives, valid UTF-8 and escaped.
std::string escapeHtml(const std::string& text);

// files::writeFileAtomically (a private O_EXCL | O_NOFOLLOW temporary, renamed into place);
// throws files::FileWriteError, a std::runtime_error, naming the file.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

// The stylesheet of the grading pages (verdict colours, tables).
const char* gradingStyle();

}  // namespace truelight::grading::detail
