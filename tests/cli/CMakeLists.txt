# End to end: build/vkphong run as outside tools run it (CLI.md).
add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main vkphong_test_support vkphong_warnings)
target_compile_definitions(cli_tests PRIVATE
  VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
  VKPHONG_SCENES="${CMAKE_SOURCE_DIR}/assets/scenes")
add_dependencies(cli_tests vkphong)
gtest_discover_tests(cli_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")
