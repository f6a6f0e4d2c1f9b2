# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# vkphong_glsl: GLSL to SPIR-V with libglslang (compile, includes, reflection) and the
# check of a shader's interface against the host's, given as plain data. Knows glslang
# and io; never sees Vulkan: no Vulkan object is needed to compile or check a shader.
add_library(vkphong_glsl STATIC
  glsl_compiler.cpp
  live_uses.cpp
  member_comment.cpp
  shader_interface.cpp
  spec_constant_reads.cpp
  user_inputs.cpp
  user_values.cpp)
target_include_directories(vkphong_glsl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_glsl BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_glsl
  PUBLIC vkphong_io
  PRIVATE vkphong_warnings vkphong_glsl_flags glslang::glslang glslang::SPIRV
          glslang::glslang-default-resource-limits)
# Debian's glslang is built without RTTI: UBSan's vptr check on calls into its classes
# would need typeinfo the library does not have (a no-op flag outside the asan preset).
set_source_files_properties(glsl_compiler.cpp live_uses.cpp shader_interface.cpp spec_constant_reads.cpp user_inputs.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
