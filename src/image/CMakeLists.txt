# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# vkphong_image: PNG encoding and decoding, the chunk walk (metadata text chunks, the
# complete-PNG check for --skip-existing) and the image comparison. Knows libpng, zlib
# and io; never sees Vulkan or scenes, so unit tests and tools use it without a device.
find_package(ZLIB REQUIRED)  # the PNG chunk walk's CRCs and inflate; libpng needs zlib anyway
add_library(vkphong_image STATIC
  png_file.cpp
  png_read.cpp
  png_grey16.cpp
  png_chunks.cpp
  png_text_read.cpp
  complete_png.cpp
  image_compare.cpp)
target_include_directories(vkphong_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_image BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_image PUBLIC vkphong_io PRIVATE vkphong_warnings PNG::PNG ZLIB::ZLIB)
# vkphong_image's internal headers, for the tests that read them (never for a library).
add_library(vkphong_image_internals INTERFACE)
target_include_directories(vkphong_image_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_image_internals INTERFACE vkphong_image)
