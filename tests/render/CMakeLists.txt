# Renderer probes on lavapipe: pixels checked against the equation on the CPU.
add_executable(render_tests
  gpu_environment.cpp
  compile_shader.cpp
  shading_probe_test.cpp
  specular_test.cpp
  point_light_probe_test.cpp
  spot_light_probe_test.cpp
  gpu_light_test.cpp
  lamp_test.cpp
  interpolation_test.cpp
  geometry_probe_test.cpp
  image_test.cpp
  shader_compile_test.cpp
  shader_interface_test.cpp
  user_inputs_test.cpp
  user_values_test.cpp
  shader_interface_table_test.cpp
  hot_reload_test.cpp
  device_choice_test.cpp
  shader_safety_test.cpp
  texture_test.cpp
  lean_shaders_test.cpp
  vertex_fed_test.cpp
  model_render_test.cpp
  orthographic_test.cpp
  frame_parts_test.cpp
  prepare_frame_test.cpp
  program_key_test.cpp
  colour_encoding_test.cpp
  light_kit_test.cpp
  points_lines_test.cpp
  material_scene.cpp
  vertex_color_test.cpp
  material_maps_test.cpp
  alpha_test.cpp
  mesh_tangents_test.cpp
  instruments_test.cpp
  pipeline_cache_file_test.cpp
  pipeline_cache_test.cpp)
target_link_libraries(render_tests PRIVATE vkphong_render_internals)  # its internal headers
target_link_libraries(render_tests PRIVATE vkphong_render vkphong_scenefile GTest::gtest PkgConfig::STB vkphong_warnings)
target_compile_definitions(render_tests PRIVATE VKPHONG_SHADERS_DOC="${CMAKE_SOURCE_DIR}/docs/shaders.md"
                                               VKPHONG_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
                                               VKPHONG_SCENES="${CMAKE_SOURCE_DIR}/assets/scenes")
gtest_discover_tests(render_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")
