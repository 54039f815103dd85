# Warnings and sanitizer flags shared by every shelfplan target.
add_library(shelfplan_flags INTERFACE)
target_compile_options(shelfplan_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
  -Wnon-virtual-dtor
  # GCC 12 reports false -Wrestrict overlaps inside std::string operator+ (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(SHELFPLAN_SANITIZE)
  target_compile_options(shelfplan_flags INTERFACE -fsanitize=address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(shelfplan_flags INTERFACE -fsanitize=address,undefined)
endif()
