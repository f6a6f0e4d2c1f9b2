# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# The scene core: the tree, limits, matrix stack, traverse, animation, camera math.
# Knows GLM only; never sees files, JSON, images' encodings, Vulkan or GLFW.
add_library(vkphong_scene STATIC
  matrix_stack.cpp
  mesh.cpp
  scene.cpp
  traverse.cpp
  traversal_trace.cpp
  draw_names.cpp
  camera_fit.cpp
  camera_projection.cpp
  model_camera.cpp
  animation.cpp
  model_animation.cpp
  pose.cpp)
target_include_directories(vkphong_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_scene BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_scene
  PUBLIC vkphong_glm
  PRIVATE vkphong_warnings)
# GLM only: every include of the library's files is checked on each build
# (cmake/forbid_includes.cmake), so a header from io, import or a parser fails it.
file(GLOB vkphong_scene_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/includes_checked.stamp
  COMMAND ${CMAKE_COMMAND} -DPREFIX=scene/ "-DFILES=${vkphong_scene_files}"
          -DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/includes_checked.stamp -P ${CMAKE_SOURCE_DIR}/cmake/forbid_includes.cmake
  DEPENDS ${vkphong_scene_files} ${CMAKE_SOURCE_DIR}/cmake/forbid_includes.cmake
  COMMENT "Checking that src/scene includes only scene/, GLM and the standard library"
  VERBATIM)
add_custom_target(vkphong_scene_includes DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/includes_checked.stamp)
add_dependencies(vkphong_scene vkphong_scene_includes)
