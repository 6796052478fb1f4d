# png_reading: the libpng read wrapper that images (readPng) and scenes (decodePng) both use:
# libpng's error handling (setjmp, the message kept), the bounds on what libpng may allocate,
# and the header and row reads. Neither library may link the other (cmake/TruelightLayering.cmake),
# so the piece they share sits below both. Each caller keeps its own input (a file, bytes in
# memory), its own checks before libpng reads (declared size, chunk walk) and its own messages.
add_library(png_reading STATIC src/png_reader.cpp)
target_include_directories(png_reading PUBLIC include)
target_link_libraries(png_reading PUBLIC PNG::PNG PRIVATE truelight_warnings)
