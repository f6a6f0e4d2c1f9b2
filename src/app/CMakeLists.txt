# vkphong, the executable: the command line (CLI11), building requests for the libraries
# (vkphong_capture, vkphong_viewer); it makes no Vulkan call of its own.
add_executable(vkphong
  main.cpp
  cli_checks.cpp
  png_info.cpp
  terminal_text.cpp
  confine_option.cpp
  info.cpp
  shader_check.cpp
  view.cpp)
target_link_libraries(vkphong PRIVATE vkphong_viewer vkphong_capture vkphong_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
# build/vkphong, as CLI.md promises.
set_target_properties(vkphong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
