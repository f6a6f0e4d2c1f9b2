# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# Dear ImGui's GLFW and Vulkan backends, compiled from the sources Debian ships with
# libimgui-dev (the library itself has the core only: PITFALLS.md).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(vkphong_imgui STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_vulkan.cpp)
target_include_directories(vkphong_imgui PUBLIC /usr/include/imgui/backends)
target_link_libraries(vkphong_imgui PUBLIC PkgConfig::IMGUI glfw Vulkan::Vulkan)

# The viewer's pure parts: sliders' values (controls), the panel's edits and the orbit
# camera. Knows scene only; never sees files, GLFW or Vulkan, so their tests need no window.
add_library(vkphong_viewer_controls STATIC controls.cpp edits.cpp orbit_camera.cpp instrument_colors.cpp tree_text.cpp)
target_include_directories(vkphong_viewer_controls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vkphong_viewer_controls BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_viewer_controls PUBLIC vkphong_scene PRIVATE vkphong_warnings)

# The window-side program: frame loop, presenter, panel, input, file watching.
add_library(vkphong_viewer STATIC
  uniform_panel.cpp
  pixel_printer.cpp
  key_bindings.cpp
  view_state.cpp
  animation_clock.cpp
  file_watch.cpp
  frame_times.cpp
  heap_policy.cpp
  presenter.cpp
  frame_composer.cpp
  imgui_layer.cpp
  input.cpp
  light_markers.cpp
  light_marker_layer.cpp
  panel.cpp
  view_message.cpp
  instrument_view.cpp
  instrument_panel.cpp
  probe_panel.cpp
  tree_panel.cpp
  viewer.cpp
  viewer_instruments.cpp
  view_window.cpp)
target_include_directories(vkphong_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_viewer
  PUBLIC vkphong_render vkphong_platform vkphong_viewer_controls
  PRIVATE vkphong_imgui vkphong_builtin_shaders vkphong_warnings)
# vkphong_viewer's internal headers, for the tests that read them (never for a library).
add_library(vkphong_viewer_internals INTERFACE)
target_include_directories(vkphong_viewer_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_viewer_internals INTERFACE vkphong_viewer)
