// tinygltf's implementation from the same header Debian's libtinygltf.so is built from:
// the executable's definitions take precedence over the library's, so tinygltf's GLB,
// data-URI and document parsing run instrumented for coverage and ASan
// (fuzz/CMakeLists.txt). stb_image still comes from libstb, as in the library.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
