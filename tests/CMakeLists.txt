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

add_subdirectory(support)
add_subdirectory(unit)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(glref)
