# Warning and sanitizer flags shared by every truelight target.
add_library(truelight_warnings INTERFACE)
target_compile_options(truelight_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wnon-virtual-dtor -Wold-style-cast)
# GCC 12 at -O3 reports -Wrestrict inside std::string's operator+ on correct code (GCC bug
# 105651, fixed in GCC 13); it is libstdc++'s inlined code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(truelight_warnings INTERFACE -Wno-restrict)
endif()
if(TRUELIGHT_WERROR)
  target_compile_options(truelight_warnings INTERFACE -Werror)
endif()

if(TRUELIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
