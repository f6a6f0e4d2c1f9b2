# Scene, io and image library tests: no GPU, no window; they run in milliseconds.
add_executable(unit_tests
  matrix_stack_test.cpp
  mesh_test.cpp
  obj_test.cpp
  obj_import_test.cpp
  obj_simple_parse_test.cpp
  loader_test.cpp
  traverse_test.cpp
  light_placement_test.cpp
  orbit_camera_test.cpp
  controls_test.cpp
  input_file_test.cpp
  input_record_test.cpp
  confine_test.cpp
  loader_safety_test.cpp
  transform_check_test.cpp
  gltf_accessor_test.cpp
  gltf_scene_test.cpp
  gltf_refusal_test.cpp
  gltf_texture_test.cpp
  texture_test.cpp
  data_uri_test.cpp
  file_reference_test.cpp
  animation_test.cpp
  pose_test.cpp
  camera_fit_test.cpp
  orthographic_test.cpp
  gltf_mutation_test.cpp
  edits_test.cpp
  gltf_lights_test.cpp
  sha256_test.cpp
  image_compare_test.cpp
  png_text_test.cpp
  batch_plan_test.cpp
  batch_shard_test.cpp
  batch_output_test.cpp)
find_package(ZLIB REQUIRED)
# tinyobjloader: the fast OBJ reader is compared with it; zlib: a damaged PNG's CRC made right.
target_link_libraries(unit_tests PRIVATE vkphong_scenefile vkphong_viewer_controls vkphong_image vkphong_capture_batch GTest::gtest_main vkphong_warnings
  nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader ZLIB::ZLIB)
gtest_discover_tests(unit_tests)
# The shipped sample meshes are loaded by a test, so a broken asset fails here.
target_compile_definitions(unit_tests PRIVATE VKPHONG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  VKPHONG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" VKPHONG_FUZZ_SEEDS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")
