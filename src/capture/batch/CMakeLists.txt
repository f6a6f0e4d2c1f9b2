# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# vkphong_capture_batch: what a batch capture renders (frames, sweeps, --params, shards),
# where it writes them and what it has finished (the manifest's lines). No Vulkan, so the
# unit tests cover it without a device. The batch runtime that renders and writes them
# (batch_runner, frame_encoders, manifest_file, batch_progress, interruption) is in
# vkphong_capture, beside the single capture it shares its setup with.
# field_text.cpp is the capture library's, built here, in the lower of its two targets,
# so that batch and capture messages name the request's fields alike.
add_library(vkphong_capture_batch STATIC
  ../field_text.cpp
  frame_plan.cpp
  shard.cpp
  output_pattern.cpp
  manifest.cpp
  params_file.cpp)
target_include_directories(vkphong_capture_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_capture_batch
  PUBLIC vkphong_io
  PRIVATE vkphong_warnings nlohmann_json::nlohmann_json)
