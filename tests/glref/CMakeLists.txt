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

# inspect --format gl, compiled by the C compiler at test time against a small harness
# (inspect_harness.c, OSMesa and libpng) and run: its image against capture's.
function(vkphong_inspect_gl_test name scene)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/inspect_gl_test.sh $<TARGET_FILE:vkphong> ${CMAKE_C_COMPILER}
            ${CMAKE_CURRENT_SOURCE_DIR}/inspect_harness.c ${scene} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${VKPHONG_TEST_ENV}" TIMEOUT 120)
endfunction()
vkphong_inspect_gl_test(inspect_gl_connecting_primitives ${CMAKE_SOURCE_DIR}/assets/scenes/connecting_primitives.json)
vkphong_inspect_gl_test(inspect_gl_connecting_primitives_set
  ${CMAKE_SOURCE_DIR}/assets/scenes/connecting_primitives.json --set bend=40 --set h=2.2)
vkphong_inspect_gl_test(inspect_gl_every_operation ${CMAKE_CURRENT_SOURCE_DIR}/inspect_boxes.json --set turn=-70)
