cmake_minimum_required(VERSION 3.25)
project(vkphong VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VKPHONG_TESTS "Build the test suite" ON)
option(VKPHONG_BENCH "Build the benchmarks" OFF)
option(VKPHONG_PYTHON "Build the vkphong Python module (src/python, docs/python.md)" ON)
# libFuzzer targets for the importers (fuzz/, cmake --preset fuzz, clang only). Only the
# scene and io libraries are configured then: no Vulkan, renderer, app, tests or benches.
option(VKPHONG_FUZZ "Build only the fuzz targets (clang, libFuzzer)" OFF)

include(cmake/Warnings.cmake)

# What the scene and io libraries need.
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Set once here, never per file (docs/architecture.md).
add_library(vkphong_glm INTERFACE)
target_link_libraries(vkphong_glm INTERFACE glm::glm)
target_compile_definitions(vkphong_glm INTERFACE
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)

if(VKPHONG_FUZZ)
  add_subdirectory(src/io)
  add_subdirectory(src/scene)
  add_subdirectory(src/import)
  add_subdirectory(fuzz)
  return()
endif()

# Threads before glslang: Debian's glslang package needs Threads::Threads (PITFALLS.md).
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PNG REQUIRED)
include(cmake/Shaders.cmake)
if(VKPHONG_PYTHON)
  include(cmake/Python.cmake)
endif()

# The header shared by C++ and GLSL (shaders/shared.h).
add_library(vkphong_shader_interface INTERFACE)
target_include_directories(vkphong_shader_interface INTERFACE ${CMAKE_SOURCE_DIR}/shaders)
target_link_libraries(vkphong_shader_interface INTERFACE vkphong_glm)

add_subdirectory(shaders)
add_subdirectory(src/io)
add_subdirectory(src/scene)
add_subdirectory(src/image)
add_subdirectory(src/import)
add_subdirectory(src/scenefile)
add_subdirectory(src/glsl)
add_subdirectory(src/gpu)
add_subdirectory(src/render)
add_subdirectory(src/capture)
add_subdirectory(src/platform)
add_subdirectory(src/viewer)
add_subdirectory(src/app)
if(VKPHONG_PYTHON)
  add_subdirectory(src/python)
endif()

if(VKPHONG_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VKPHONG_BENCH)
  add_subdirectory(bench)
endif()
