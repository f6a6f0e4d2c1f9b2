find_package(GTest REQUIRED)
include(GoogleTest)

# Every test runs on lavapipe with the validation layer on (any message fails it).
# The loader wants a private XDG_RUNTIME_DIR (PITFALLS.md).
set(VKPHONG_TEST_XDG ${CMAKE_BINARY_DIR}/test-xdg)
file(MAKE_DIRECTORY ${VKPHONG_TEST_XDG})
file(CHMOD ${VKPHONG_TEST_XDG} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
set(VKPHONG_TEST_ENV
  "VKPHONG_VALIDATION=1"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "XDG_RUNTIME_DIR=${VKPHONG_TEST_XDG}"
  "LP_NUM_THREADS=1")

# A gtest binary that runs build/vkphong as outside tools do (tests/cli, tests/viewer).
function(vkphong_add_binary_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main vkphong_test_support vkphong_warnings)
  target_compile_definitions(${name} PRIVATE
    VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
    VKPHONG_SCENES="${CMAKE_SOURCE_DIR}/assets/scenes")
  add_dependencies(${name} vkphong)
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")
endfunction()

add_subdirectory(support)
add_subdirectory(unit)
add_subdirectory(capture)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(glref)
add_subdirectory(slurm)
add_subdirectory(ffmpeg)
