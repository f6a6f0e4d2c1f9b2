# The scene core: the tree, limits, matrix stack, traverse, animation, camera math.
# Knows GLM only; never sees files, JSON, images' encodings, Vulkan or GLFW.
add_library(vkphong_scene STATIC
  matrix_stack.cpp
  mesh.cpp
  scene.cpp
  json_path.cpp
  quoted.cpp
  traverse.cpp
  transform_check.cpp
  camera_fit.cpp
  camera_projection.cpp
  model_camera.cpp
  animation.cpp
  pose.cpp)
target_include_directories(vkphong_scene PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_scene BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_scene
  PUBLIC vkphong_glm
  PRIVATE vkphong_warnings)
