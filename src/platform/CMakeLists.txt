# Headers: public in include/ (as "lib/x.h"), internal beside their .cpp (relative to this folder).
find_package(glfw3 CONFIG REQUIRED)

add_library(vkphong_platform STATIC
  window.cpp
  swapchain.cpp)
target_include_directories(vkphong_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkphong_platform PUBLIC vkphong_gpu glfw PRIVATE vkphong_warnings)
target_compile_definitions(vkphong_platform PUBLIC GLFW_INCLUDE_NONE)
