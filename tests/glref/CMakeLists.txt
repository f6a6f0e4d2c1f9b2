# vkphong against OpenGL's fixed-function pipeline (OSMesa, software), docs/cli.md --samples.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(glref_tests
  ${CMAKE_SOURCE_DIR}/tests/render/gpu_environment.cpp
  gl_reference.cpp
  gl_reference_test.cpp
  gl_positional_test.cpp)
target_include_directories(glref_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
target_link_libraries(glref_tests PRIVATE vkphong_render vkphong_scenefile GTest::gtest PkgConfig::OSMESA vkphong_warnings)
target_compile_definitions(glref_tests PRIVATE VKPHONG_SCENES="${CMAKE_SOURCE_DIR}/assets/scenes"
                                              VKPHONG_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
gtest_discover_tests(glref_tests PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}")
