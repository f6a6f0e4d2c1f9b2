# vkphong, the executable: the command line (CLI11). main.cpp makes the subcommands; each
# has a small file that parses its options into a request and calls a library
# (vkphong_capture, vkphong_viewer, gpu's device survey). No Vulkan call of its own.
add_executable(vkphong
  main.cpp
  common_options.cpp
  capture_command.cpp
  compare_command.cpp
  inspect_command.cpp
  probe_command.cpp
  cli_checks.cpp
  option_names.cpp
  png_info.cpp
  terminal_text.cpp
  confine_option.cpp
  info.cpp
  shader_check.cpp
  view.cpp)
target_link_libraries(vkphong PRIVATE vkphong_viewer vkphong_capture vkphong_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
# build/vkphong, as docs/cli.md promises.
set_target_properties(vkphong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
