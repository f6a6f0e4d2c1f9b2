# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
# The vkphong scene file reader (docs/scene_format.md): JSON with errors that name the
# JSON path, the camera/light/animation/import readers, and sceneForModel. Knows scene,
# import and JSON; never sees Vulkan, GLFW or the CLI.
# simdjson parses valid scene files fast (fast_document.h); GLOBAL, as the tests and the
# programs that link the library are in other folders.
find_package(simdjson CONFIG REQUIRED GLOBAL)
add_library(vkphong_scenefile STATIC
  loader.cpp
  fast_document.cpp
  json_value.cpp
  camera_reader.cpp
  animation_reader.cpp
  light_reader.cpp
  import_reader.cpp
  model_scene.cpp
  node_paths.cpp
  transform_check.cpp)
target_include_directories(vkphong_scenefile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Searched before the system paths: a Vulkan or GLFW include here fails to compile.
target_include_directories(vkphong_scenefile BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/cmake/forbid)
target_link_libraries(vkphong_scenefile
  PUBLIC vkphong_import
  PRIVATE vkphong_warnings vkphong_io nlohmann_json::nlohmann_json simdjson::simdjson)
# vkphong_scenefile's internal headers, for the tests that read them (never for a library).
add_library(vkphong_scenefile_internals INTERFACE)
target_include_directories(vkphong_scenefile_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_scenefile_internals INTERFACE vkphong_scenefile nlohmann_json::nlohmann_json simdjson::simdjson)
