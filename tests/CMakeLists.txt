find_package(GTest REQUIRED)
include(GoogleTest)

# Every test runs on lavapipe with the validation layer on (any message fails it).
# The loader wants a private XDG_RUNTIME_DIR (PITFALLS.md). XDG_CACHE_HOME: the tests'
# pipeline caches (vkphong's and Mesa's shader cache) stay in the build tree, not ~/.cache.
set(VKPHONG_TEST_XDG ${CMAKE_BINARY_DIR}/test-xdg)
file(MAKE_DIRECTORY ${VKPHONG_TEST_XDG})
file(CHMOD ${VKPHONG_TEST_XDG} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
set(VKPHONG_TEST_ENV
  "VKPHONG_VALIDATION=1"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "XDG_RUNTIME_DIR=${VKPHONG_TEST_XDG}"
  "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache"
  "LP_NUM_THREADS=1")

# A gtest binary that runs build/vkphong as outside tools do (tests/cli, tests/viewer).
function(vkphong_add_binary_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main vkphong_test_support vkphong_warnings)
  target_compile_definitions(${name} PRIVATE
    VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
    VKPHONG_SCENES="${CMAKE_SOURCE_DIR}/assets/scenes" VKPHONG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  add_dependencies(${name} vkphong)
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")
endfunction()

# A library's own tests with no GPU and no window, one binary per room: they run in
# milliseconds. The data folders are where tests read shipped assets, test files and seeds.
function(vkphong_add_unit_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} vkphong_unit_support GTest::gtest_main vkphong_warnings)
  target_compile_definitions(${name} PRIVATE VKPHONG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    VKPHONG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" VKPHONG_FUZZ_SEEDS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")
  gtest_discover_tests(${name})
endfunction()

add_subdirectory(support)
add_subdirectory(headers)
add_subdirectory(io)
add_subdirectory(scene)
add_subdirectory(import)
add_subdirectory(scenefile)
add_subdirectory(image)
add_subdirectory(capture)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(glref)
add_subdirectory(slurm)
add_subdirectory(ffmpeg)
if(VKPHONG_PYTHON)
  add_subdirectory(python)
endif()
