# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
add_library(vkphong_render STATIC
  shading.cpp
  frame.cpp
  scene_buffers.cpp
  scene_textures.cpp
  material_maps.cpp
  mesh_tangents.cpp
  draw_order.cpp
  renderer.cpp
  vertex_fed.cpp
  renderer_target.cpp
  renderer_instruments.cpp
  instrument_pipelines.cpp
  program_cache.cpp
  builtin_variants.cpp
  capture.cpp
  capture_ring.cpp
  pixel_printf.cpp
  frame_parts.cpp
  shader_files.cpp
  shader_check.cpp
  shader_interface_table.cpp
  screen_pass.cpp
  shader_hash.cpp
  user_set.cpp)
target_include_directories(vkphong_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_render
  PUBLIC vkphong_gpu vkphong_glsl vkphong_scene vkphong_shader_interface vkphong_io vkphong_image
  PRIVATE vkphong_builtin_shaders vkphong_warnings)
# vkphong_render's internal headers, for the tests that read them (never for a library).
add_library(vkphong_render_internals INTERFACE)
target_include_directories(vkphong_render_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_render_internals INTERFACE vkphong_render)
