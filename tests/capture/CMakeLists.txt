# The capture library's tests (vkphong_capture): the batch's encoders, manifest file and
# progress line, the metadata chunks and camera placement. Only the metadata's device
# chunks need a device (lavapipe); the rest runs in milliseconds.
add_executable(capture_tests
  frame_encoders_test.cpp
  manifest_file_test.cpp
  batch_progress_test.cpp
  metadata_test.cpp
  camera_placement_test.cpp)
target_link_libraries(capture_tests PRIVATE vkphong_capture vkphong_unit_support GTest::gtest_main vkphong_warnings)
gtest_discover_tests(capture_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")

add_subdirectory(batch)
