# The capture library's tests (vkphong_capture): the batch's encoders, manifest file and
# progress line, the metadata chunks, camera placement and the fields messages name.
# Only the metadata's device chunks need a device (lavapipe); the rest runs in milliseconds.
add_executable(capture_tests
  frame_encoders_test.cpp
  manifest_file_test.cpp
  batch_progress_test.cpp
  metadata_test.cpp
  camera_placement_test.cpp
  field_text_test.cpp)
target_link_libraries(capture_tests PRIVATE vkphong_capture GTest::gtest_main vkphong_warnings)
target_include_directories(capture_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)  # test_util.h: TempDir
gtest_discover_tests(capture_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")
