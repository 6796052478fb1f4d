// A structural check of PLY files before assimp reads them. assimp 5.2's PLY reader loops
// forever on a header without end_header, crashes on a truncated binary body and accepts
// out-of-range face indices; this check refuses those files with a message instead.
#pragma once

#include <filesystem>

namespace truelight::scenes::detail {

// Throws AssetError naming the file when its header is malformed or, for the binary formats,
// when the body is shorter than the header says or a face index is out of range. ASCII bodies
// are left to assimp.
void checkPlyFile(const std::filesystem::path& file);

}  // namespace truelight::scenes::detail
