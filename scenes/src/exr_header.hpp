// The header of an EXR file, walked by the project before OpenEXR reads the file. OpenEXR 3.1
// sizes its buffers from the header before it reads the bytes they stand for: a string
// attribute is resized to its declared length (a 3 KB file declaring 1.3 GB took 1.3 GB), the
// chunk offset table to the chunk count the data window and tiles imply. So every attribute must
// fit in the file, the offset table the header implies must fit in what follows it, and only the
// attributes truelight needs are decoded: the data window (whose size is checked against the
// budget here, before OpenEXR allocates anything), the compression and the tiles.
#pragma once

#include <string_view>

namespace truelight::scenes::detail {

struct ExrLayout {
  int width = 0;
  int height = 0;
};

// Throws AssetError: truncated or inconsistent headers, multi-part and deep files, chunk offset
// tables longer than the file.
ExrLayout checkExrHeader(std::string_view bytes);

}  // namespace truelight::scenes::detail
