# Running programs from tests: to completion, or in the background (Xvfb, the viewer).
add_library(vkphong_test_support STATIC run_command.cpp process.cpp png_compare.cpp)
target_include_directories(vkphong_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_test_support PUBLIC PkgConfig::STB PRIVATE vkphong_warnings)

# Header-only helpers of the library tests: hand-written matrices, a temporary folder
# (test_util.h), glTF files written by hand (gltf_data.h) and scene text (scene_json.h).
add_library(vkphong_unit_support INTERFACE)
target_include_directories(vkphong_unit_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
