add_library(vkphong_gpu STATIC
  check.cpp
  instance.cpp
  device.cpp
  memory.cpp
  buffer.cpp
  image.cpp
  shader.cpp
  pipeline.cpp
  descriptors.cpp
  commands.cpp
  glsl_compiler.cpp)
target_include_directories(vkphong_gpu PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkphong_gpu
  PUBLIC Vulkan::Vulkan
  PRIVATE vkphong_warnings glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
target_compile_definitions(vkphong_gpu PRIVATE VKPHONG_SOURCE_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
