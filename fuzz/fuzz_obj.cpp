// OBJ import of arbitrary bytes. A line "#MTL" splits the input: what follows it is
// written as model.mtl beside the OBJ, so `mtllib model.mtl` reaches the material parser.
#include "scratch.h"

#include "obj/obj_import.h"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vkphong;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const std::size_t split = bytes.find("\n#MTL\n");
    const std::size_t objSize = split == std::string_view::npos ? size : split + 1;
    const std::filesystem::path file = fuzz::writeScratch("model.obj", data, objSize);
    if (objSize < size) fuzz::writeScratch("model.mtl", data + split + 6, size - split - 6);
    fuzz::importOrRefuse([&] { return import::importObj(file, fuzz::smallBudget()); });
    fuzz::removeScratch("model.obj");
    fuzz::removeScratch("model.mtl");
    return 0;
}
