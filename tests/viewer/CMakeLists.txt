# The viewer in a real window on an Xvfb display of the test's own.
vkphong_add_binary_test(viewer_tests viewer_test.cpp)
vkphong_add_binary_test(viewer_keys_tests viewer_keys_test.cpp)
vkphong_add_binary_test(viewer_reload_tests viewer_reload_test.cpp)

# The viewer's controls library: sliders' values, the panel's edits, the orbit camera.
vkphong_add_unit_test(viewer_controls_tests
  SOURCES controls_test.cpp edits_test.cpp orbit_camera_test.cpp instrument_colors_test.cpp tree_text_test.cpp
  LIBS vkphong_viewer_controls vkphong_scenefile)

# The viewer library's plain logic (key table, view state), no window: milliseconds.
add_executable(viewer_unit_tests view_state_test.cpp key_table_test.cpp heap_policy_test.cpp light_markers_test.cpp
               animation_clock_test.cpp probe_lines_test.cpp)
target_link_libraries(viewer_unit_tests PRIVATE vkphong_viewer_internals)  # its internal headers
target_link_libraries(viewer_unit_tests PRIVATE vkphong_viewer vkphong_scenefile GTest::gtest_main vkphong_warnings)
target_compile_definitions(viewer_unit_tests PRIVATE
  VKPHONG_SCENES="${CMAKE_SOURCE_DIR}/assets/scenes" VKPHONG_README="${CMAKE_SOURCE_DIR}/README.md")
gtest_discover_tests(viewer_unit_tests)
vkphong_add_binary_test(viewer_own_input_tests viewer_own_input_test.cpp)
target_compile_definitions(viewer_own_input_tests PRIVATE VKPHONG_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
vkphong_add_binary_test(viewer_confine_tests viewer_confine_test.cpp)
target_compile_definitions(viewer_confine_tests PRIVATE VKPHONG_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
vkphong_add_binary_test(viewer_instruments_tests viewer_instruments_test.cpp)
