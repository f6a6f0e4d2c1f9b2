add_executable(vkphong
  main.cpp
  errors.cpp
  scene_input.cpp
  capture.cpp
  info.cpp)
target_link_libraries(vkphong PRIVATE vkphong_render vkphong_warnings CLI11::CLI11)
# build/vkphong, as CLI.md promises.
set_target_properties(vkphong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
