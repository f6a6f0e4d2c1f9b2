// glTF import of arbitrary bytes: each input is tried as a .gltf (JSON; its buffers and
// images may be data URIs or files beside it) and as a .glb (binary container).
#include "scratch.h"

#include "gltf/gltf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vkphong;
    for (const char* name : {"model.gltf", "model.glb"}) {
        const std::filesystem::path file = fuzz::writeScratch(name, data, size);
        fuzz::importOrRefuse([&] { return import::importGltf(file, fuzz::smallBudget()); });
        fuzz::removeScratch(name);
    }
    return 0;
}
