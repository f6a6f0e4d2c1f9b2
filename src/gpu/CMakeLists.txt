# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# vkphong_gpu: Vulkan objects (instance, device, memory, buffers, images, shader modules,
# pipelines and their cache on disk, descriptors, commands). Never sees scenes, GLFW or
# glslang (src/glsl compiles).
add_library(vkphong_gpu STATIC
  check.cpp
  instance.cpp
  device.cpp
  device_survey.cpp
  memory.cpp
  buffer.cpp
  image.cpp
  shader.cpp
  pipeline.cpp
  pipeline_cache.cpp
  pipeline_cache_file.cpp
  descriptors.cpp
  commands.cpp
  texture_upload.cpp)
target_include_directories(vkphong_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_gpu PUBLIC Vulkan::Vulkan vkphong_io PRIVATE vkphong_warnings)
