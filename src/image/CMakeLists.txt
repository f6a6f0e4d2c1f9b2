# vkphong_image: PNG encoding and decoding, the chunk walk (metadata text chunks, the
# complete-PNG check for --skip-existing) and the image comparison. Knows libpng, zlib
# and io; never sees Vulkan or scenes, so unit tests and tools use it without a device.
find_package(ZLIB REQUIRED)  # the PNG chunk walk's CRCs and inflate; libpng needs zlib anyway
add_library(vkphong_image STATIC
  png_file.cpp
  png_read.cpp
  png_chunks.cpp
  png_text_read.cpp
  complete_png.cpp
  image_compare.cpp)
target_include_directories(vkphong_image PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_image BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_image PUBLIC vkphong_io PRIVATE vkphong_warnings PNG::PNG ZLIB::ZLIB)
