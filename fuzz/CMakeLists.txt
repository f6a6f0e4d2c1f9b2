# libFuzzer targets (cmake --preset fuzz; run them with scripts/fuzz-smoke.sh). The
# preset compiles every library with -fsanitize=fuzzer-no-link,address,undefined, so
# the importers' branches guide the fuzzer; only the targets link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VKPHONG_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
endif()

add_library(vkphong_fuzz_support STATIC scratch.cpp)
target_link_libraries(vkphong_fuzz_support PUBLIC vkphong_import PRIVATE vkphong_warnings)

function(vkphong_add_fuzz name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vkphong_fuzz_support vkphong_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# tinygltf is compiled here too, instrumented: Debian ships it as a shared library built
# without coverage or ASan, which would leave the fuzzer blind inside it. The OBJ and MTL
# readers are vkphong's own (src/import/obj), instrumented with the libraries.
vkphong_add_fuzz(fuzz_gltf fuzz_gltf.cpp tinygltf_instrumented.cpp)
target_link_libraries(fuzz_gltf PRIVATE vkphong_import_internals)  # its internal headers
target_link_libraries(fuzz_gltf PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)
vkphong_add_fuzz(fuzz_obj fuzz_obj.cpp)
target_link_libraries(fuzz_obj PRIVATE vkphong_import_internals)  # its internal headers
# Third-party code: its warnings are not ours to fix.
set_source_files_properties(tinygltf_instrumented.cpp PROPERTIES COMPILE_OPTIONS -w)
