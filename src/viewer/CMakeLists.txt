# Dear ImGui's GLFW and Vulkan backends, compiled from the sources Debian ships with
# libimgui-dev (the library itself has the core only: PITFALLS.md).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(vkphong_imgui STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_vulkan.cpp)
target_include_directories(vkphong_imgui PUBLIC /usr/include/imgui/backends)
target_link_libraries(vkphong_imgui PUBLIC PkgConfig::IMGUI glfw Vulkan::Vulkan)

# The window-side program: frame loop, presenter, panel, input, file watching.
add_library(vkphong_viewer STATIC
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
  viewer.cpp)
target_include_directories(vkphong_viewer PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkphong_viewer
  PUBLIC vkphong_render vkphong_platform
  PRIVATE vkphong_imgui vkphong_warnings)
