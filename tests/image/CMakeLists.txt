# The image library: comparison rules and PNG text chunks.
find_package(ZLIB REQUIRED)  # a damaged PNG's CRC made right
vkphong_add_unit_test(image_tests
  SOURCES image_compare_test.cpp png_text_test.cpp png_grey16_test.cpp
  LIBS vkphong_image_internals ZLIB::ZLIB)
