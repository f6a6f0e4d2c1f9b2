# The viewer in a real window on an Xvfb display of the test's own.
add_executable(viewer_tests viewer_test.cpp)
target_link_libraries(viewer_tests PRIVATE GTest::gtest_main vkphong_test_support vkphong_warnings)
target_compile_definitions(viewer_tests PRIVATE
  VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
  VKPHONG_SCENES="${CMAKE_SOURCE_DIR}/assets/scenes")
add_dependencies(viewer_tests vkphong)
gtest_discover_tests(viewer_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")
