# The version and git commit for --version, refreshed at every build.
set(VKPHONG_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(vkphong_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${VKPHONG_VERSION_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/Version.cmake
  BYPRODUCTS ${VKPHONG_VERSION_CPP}
  COMMENT "version.cpp")

add_executable(vkphong
  ${VKPHONG_VERSION_CPP}
  main.cpp
  cli_checks.cpp
  errors.cpp
  render_options.cpp
  camera_options.cpp
  scene_input.cpp
  capture.cpp
  capture_setup.cpp
  batch_capture.cpp
  batch_progress.cpp
  manifest_file.cpp
  frame_encoders.cpp
  interruption.cpp
  metadata.cpp
  reference_check.cpp
  compare.cpp
  png_info.cpp
  terminal_text.cpp
  output_check.cpp
  confine_option.cpp
  info.cpp
  shader_check.cpp
  view.cpp)
target_link_libraries(vkphong PRIVATE vkphong_viewer vkphong_scenefile vkphong_batch vkphong_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
# build/vkphong, as CLI.md promises.
add_dependencies(vkphong vkphong_version)
set_target_properties(vkphong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
