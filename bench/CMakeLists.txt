# Benchmarks print figures; they are not tests (cmake --preset bench).
add_executable(capture_bench capture_bench.cpp)
target_compile_definitions(capture_bench PRIVATE
  VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
  VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(capture_bench PRIVATE vkphong_warnings)
add_dependencies(capture_bench vkphong)

add_executable(reload_bench reload_bench.cpp)
target_compile_definitions(reload_bench PRIVATE
  VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
  VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(reload_bench PRIVATE vkphong_test_support vkphong_warnings)
add_dependencies(reload_bench vkphong)

# Not in ctest: a 10000-frame run of the viewer with reloads and resizes, memory sampled.
add_executable(soak_bench soak_bench.cpp)
target_compile_definitions(soak_bench PRIVATE
  VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
  VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(soak_bench PRIVATE vkphong_test_support vkphong_warnings)
add_dependencies(soak_bench vkphong)
