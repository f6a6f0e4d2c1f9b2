# vkphong_batch: whether a batch frame on disk is a complete PNG (--skip-existing). The
# rest of the batch moved to src/capture/batch; this file is on its way to src/image.
add_library(vkphong_batch STATIC
  complete_png.cpp)
target_include_directories(vkphong_batch PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkphong_batch
  PUBLIC vkphong_io
  PRIVATE vkphong_image vkphong_warnings)
