# Warning and sanitizer flags shared by every truelight target.
add_library(truelight_warnings INTERFACE)
target_compile_options(truelight_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wnon-virtual-dtor -Wold-style-cast)
if(TRUELIGHT_WERROR)
  target_compile_options(truelight_warnings INTERFACE -Werror)
endif()

if(TRUELIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
