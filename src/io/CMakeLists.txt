# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# vkphong_io: reading inputs and writing outputs without harming what is on disk, and
# the SHA-256 of what was read (Nettle). Used by scene (which must stay free of Vulkan)
# and gpu, so it depends on neither.
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
add_library(vkphong_io STATIC
  byte_limit.cpp
  input_file.cpp
  input_record.cpp
  confine.cpp
  huge_pages.cpp
  output_file.cpp
  sha256.cpp)
target_include_directories(vkphong_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_io PRIVATE vkphong_warnings PkgConfig::NETTLE)
