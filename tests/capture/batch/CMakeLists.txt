# The batch's pure half (vkphong_capture_batch): frame plans, shards, output names and the
# complete-PNG check of --skip-existing.
find_package(ZLIB REQUIRED)  # a damaged PNG's CRC made right
vkphong_add_unit_test(batch_tests
  SOURCES batch_plan_test.cpp batch_shard_test.cpp batch_output_test.cpp
  LIBS vkphong_capture_batch vkphong_image_internals nlohmann_json::nlohmann_json ZLIB::ZLIB)
