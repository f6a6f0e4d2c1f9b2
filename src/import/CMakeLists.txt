# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# The model importers behind one dispatch by extension (import.h: importModel, isModelFile):
# glTF (gltf/), OBJ with MTL (obj/), image decoding (texture/), each
# giving an ImportedModel of scene types. Knows scene, io (reading input files) and the
# glTF/OBJ/image parsers; never sees the vkphong scene format, Vulkan, GLFW or the CLI.
add_library(vkphong_import STATIC
  import.cpp
  default_material.cpp
  data_uri.cpp
  file_reference.cpp
  json_parse.cpp
  json_path.cpp
  quoted.cpp
  gltf/glb.cpp
  gltf/gltf_check.cpp
  gltf/gltf_file.cpp
  gltf/gltf_accessor.cpp
  gltf/gltf_animation.cpp
  gltf/gltf_texture_info.cpp
  gltf/gltf_primitive.cpp
  gltf/gltf_material.cpp
  gltf/gltf_material_maps.cpp
  gltf/gltf_reader_error.cpp
  gltf/gltf_texture.cpp
  gltf/gltf_import.cpp
  gltf/gltf_lights.cpp
  obj/obj.cpp
  obj/obj_mesh.cpp
  obj/obj_mtl.cpp
  obj/obj_reader.cpp
  obj/obj_text.cpp
  obj/obj_triangulate.cpp
  obj/shared_vertices.cpp
  obj/obj_import.cpp
  texture/texture.cpp
  texture/image_header.cpp)
target_include_directories(vkphong_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_import BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_import
  PUBLIC vkphong_scene vkphong_io
  PRIVATE vkphong_warnings nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF PkgConfig::STB)
# vkphong_import's internal headers, for the tests that read them (never for a library).
add_library(vkphong_import_internals INTERFACE)
target_include_directories(vkphong_import_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_import_internals INTERFACE vkphong_import)
