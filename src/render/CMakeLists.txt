# vkphong_image: PNG encoding and decoding and the image comparison, with no Vulkan, so
# unit tests and tools can use them without a device.
find_package(ZLIB REQUIRED)  # the PNG chunk walk's CRCs and inflate; libpng needs zlib anyway
add_library(vkphong_image STATIC
  png_file.cpp
  png_read.cpp
  png_chunks.cpp
  png_text_read.cpp
  image_compare.cpp)
target_include_directories(vkphong_image PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkphong_image PUBLIC vkphong_io PRIVATE vkphong_warnings PNG::PNG ZLIB::ZLIB)

add_library(vkphong_render STATIC
  shading.cpp
  frame.cpp
  scene_buffers.cpp
  scene_textures.cpp
  renderer.cpp
  builtin_variants.cpp
  capture.cpp
  capture_ring.cpp
  frame_parts.cpp
  shader_files.cpp
  shader_interface_table.cpp)
target_include_directories(vkphong_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkphong_render
  PUBLIC vkphong_gpu vkphong_scene vkphong_shader_interface vkphong_io vkphong_image
  PRIVATE vkphong_builtin_shaders vkphong_warnings)
