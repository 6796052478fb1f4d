# images: the layered float images both renderers return (LayeredImage, its planes and their
# allocator), the render layers' names and mask bits, and the EXR (OpenEXR) and PNG (libpng)
# codecs. It sits below the renderers and reports: it knows no scene, no renderer and no
# comparison. It links no OpenImageIO: that library's ~200 shared dependencies cost every
# truelight run its start-up (docs/PERFORMANCE.md, "Start-up").
add_library(images STATIC
  src/image_format.cpp
  src/layered_image.cpp
  src/plane_allocator.cpp
  src/png_codec.cpp
  src/render_layers.cpp)
target_include_directories(images PUBLIC include)
target_link_libraries(images PRIVATE files png_reading OpenEXR::OpenEXR PNG::PNG TBB::tbb truelight_warnings)

# The tests compare the decoders with OpenImageIO's and write the files it writes.
truelight_add_test(images_test LABEL cpu
                   SOURCES tests/layered_image_test.cpp tests/png_codec_test.cpp
                   LIBS images truelight_test_support OpenImageIO::OpenImageIO PNG::PNG)
