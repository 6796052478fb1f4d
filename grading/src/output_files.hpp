// Small helpers the report writers share: HTML escaping and files written whole or not at all.
#pragma once

#include <filesystem>
#include <string>

namespace truelight::grading::detail {

std::string escapeHtml(const std::string& text);

// Writes `text` under a temporary name beside `file` and renames it into place; throws
// std::runtime_error naming the file.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

// The stylesheet of the grading pages (verdict colours, tables).
const char* gradingStyle();

}  // namespace truelight::grading::detail
