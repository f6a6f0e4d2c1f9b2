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
  texture_upload.cpp
  glsl_compiler.cpp
  shader_interface.cpp)
target_include_directories(vkphong_gpu PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkphong_gpu
  PUBLIC Vulkan::Vulkan vkphong_io
  PRIVATE vkphong_warnings vkphong_glsl_flags glslang::glslang glslang::SPIRV
          glslang::glslang-default-resource-limits)
# Debian's glslang is built without RTTI: UBSan's vptr check on calls into its classes
# would need typeinfo the library does not have (a no-op flag outside the asan preset).
set_source_files_properties(glsl_compiler.cpp shader_interface.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
