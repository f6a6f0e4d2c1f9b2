// tinyobjloader's implementation from the same header Debian's libtinyobjloader.so is
// built from: the executable's definitions take precedence over the library's, so the
// OBJ and MTL parsers run instrumented for coverage and ASan (fuzz/CMakeLists.txt).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
