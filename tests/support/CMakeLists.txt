# Running programs from tests: to completion, or in the background (Xvfb, the viewer).
add_library(vkphong_test_support STATIC run_command.cpp process.cpp png_compare.cpp)
target_include_directories(vkphong_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_test_support PUBLIC PkgConfig::STB PRIVATE vkphong_warnings)
