# vkphong_batch: what a batch capture renders (frames, sweeps, --params, shards), where
# it writes them and what it has finished (complete PNGs, the manifest). No Vulkan, so
# the unit tests cover it without a device.
add_library(vkphong_batch STATIC
  frame_plan.cpp
  shard.cpp
  output_pattern.cpp
  manifest.cpp
  params_file.cpp)
target_include_directories(vkphong_batch PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkphong_batch
  PUBLIC vkphong_io
  PRIVATE vkphong_warnings nlohmann_json::nlohmann_json)
