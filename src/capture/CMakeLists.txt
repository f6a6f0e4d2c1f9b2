# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# vkphong_capture: a scene rendered headlessly to PNGs, one frame or a batch (batch/):
# the capture request, scene input with overrides, camera placement, provenance
# metadata, the reference check, output checks, the exit status of each error class.
# It knows render, scene, image and io; it never sees GLFW or CLI11 (src/app builds its
# requests from the command line).

# The version and git commit for --version and the Software chunk, refreshed at every build.
set(VKPHONG_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(vkphong_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${VKPHONG_VERSION_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/Version.cmake
  BYPRODUCTS ${VKPHONG_VERSION_CPP}
  COMMENT "version.cpp")

add_subdirectory(batch)

add_library(vkphong_capture STATIC
  ${VKPHONG_VERSION_CPP}
  errors.cpp
  render_options.cpp
  camera_placement.cpp
  scene_input.cpp
  capture.cpp
  capture_setup.cpp
  capture_gpu.cpp
  capture_session.cpp
  pixel_printf.cpp
  probe.cpp
  probe_json.cpp
  probe_text.cpp
  playground_inputs.cpp
  compare.cpp
  inspect.cpp
  inspect_text.cpp
  inspect_json.cpp
  inspect_gl.cpp
  inspect_gl_parts.cpp
  metadata.cpp
  reference_check.cpp
  output_check.cpp
  instrument_outputs.cpp
  batch/batch_runner.cpp
  batch/batch_progress.cpp
  batch/manifest_file.cpp
  batch/frame_encoders.cpp
  batch/interruption.cpp)
add_dependencies(vkphong_capture vkphong_version)
target_include_directories(vkphong_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_capture
  PUBLIC vkphong_render vkphong_scenefile vkphong_image vkphong_io vkphong_capture_batch Threads::Threads
  PRIVATE vkphong_warnings nlohmann_json::nlohmann_json)
# vkphong_capture's internal headers, for the tests that read them (never for a library).
add_library(vkphong_capture_internals INTERFACE)
target_include_directories(vkphong_capture_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_capture_internals INTERFACE vkphong_capture)
