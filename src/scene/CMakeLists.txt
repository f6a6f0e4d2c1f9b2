add_library(vkphong_scene STATIC
  matrix_stack.cpp
  mesh.cpp
  obj.cpp
  obj_mesh.cpp
  obj_mtl.cpp
  obj_simple_parse.cpp
  obj_text_check.cpp
  obj_triangulate.cpp
  shared_vertices.cpp
  scene.cpp
  json_path.cpp
  json_parse.cpp
  loader.cpp
  traverse.cpp
  transform_check.cpp
  orbit_camera.cpp
  controls.cpp
  edits.cpp
  camera_fit.cpp
  camera_projection.cpp
  camera_reader.cpp
  model_camera.cpp
  animation.cpp
  animation_reader.cpp
  light_reader.cpp
  import_reader.cpp
  model_scene.cpp
  glb.cpp
  data_uri.cpp
  file_reference.cpp
  gltf_check.cpp
  gltf_file.cpp
  gltf_accessor.cpp
  gltf_primitive.cpp
  gltf_material.cpp
  gltf_texture.cpp
  gltf_import.cpp
  gltf_lights.cpp
  texture.cpp
  image_header.cpp
  obj_import.cpp)
target_include_directories(vkphong_scene PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_scene BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_scene
  PUBLIC vkphong_glm vkphong_io
  PRIVATE vkphong_warnings nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF PkgConfig::STB)
