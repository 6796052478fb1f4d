# images: the layered float images both renderers return (LayeredImage, its planes and their
# allocator), the render layers' names and mask bits, and the EXR and PNG codecs. It sits below
# the renderers and reports: it knows no scene, no renderer and no comparison.
add_library(images STATIC
  src/layered_image.cpp
  src/plane_allocator.cpp
  src/render_layers.cpp)
target_include_directories(images PUBLIC include)
target_link_libraries(images PRIVATE files OpenImageIO::OpenImageIO OpenEXR::OpenEXR TBB::tbb
                                     truelight_warnings)

truelight_add_test(images_test LABEL cpu SOURCES tests/layered_image_test.cpp
                   LIBS images OpenImageIO::OpenImageIO)
