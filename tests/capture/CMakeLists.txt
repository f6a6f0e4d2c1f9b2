# The capture library's tests (vkphong_capture): the batch's encoders, manifest file and
# progress line, the metadata chunks, camera placement, the pose of a scene input and the
# fields messages name, with no device: they run in milliseconds.
add_executable(capture_tests
  frame_encoders_test.cpp
  manifest_file_test.cpp
  batch_progress_test.cpp
  metadata_test.cpp
  camera_placement_test.cpp
  scene_input_test.cpp
  field_text_test.cpp
  instrument_outputs_test.cpp
  phase_timer_test.cpp)
target_link_libraries(capture_tests PRIVATE vkphong_capture_internals)  # its internal headers
target_link_libraries(capture_tests PRIVATE vkphong_capture vkphong_unit_support GTest::gtest_main vkphong_warnings)
# No Vulkan environment: a test here that reached for a device would fail.
gtest_discover_tests(capture_tests)

# The metadata's device and driver chunks need a device (lavapipe), as render_tests do.
add_executable(capture_device_tests metadata_device_test.cpp)
target_link_libraries(capture_device_tests PRIVATE vkphong_capture GTest::gtest_main vkphong_warnings)
gtest_discover_tests(capture_device_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")

# The probe's sums against capture's PNG at every pixel of a small image (lavapipe).
add_executable(capture_probe_tests probe_every_pixel_test.cpp)
target_link_libraries(capture_probe_tests PRIVATE vkphong_capture GTest::gtest_main vkphong_warnings)
gtest_discover_tests(capture_probe_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")

add_subdirectory(batch)
