// Wavefront OBJ as one mesh for the scene's `{"obj": path}`: every face, whatever its
// usemtl, since the scene gives the material. The mtllib files are not read.
#include "import/obj/obj.h"

#include "obj/obj_mesh.h"

#include <stdexcept>
#include <string>

namespace vkphong::import {

scene::Mesh loadObj(const std::filesystem::path& path, std::size_t maxTriangles, std::vector<std::string>* warnings) {
    const ObjData data = parseObj(path, nullptr);
    if (const std::size_t triangles = objTriangleCount(data); triangles > maxTriangles) {
        throw std::runtime_error(path.string() + ": at most " + std::to_string(maxTriangles) +
                                 " triangles per mesh are supported, got " + std::to_string(triangles));
    }
    ObjMeshes built = buildObjMeshes(path, data, [](int) { return 0; });
    requireFaces(path, built);
    if (warnings) {
        for (std::string& w : objWarnings(path, built)) warnings->push_back(std::move(w));
    }
    return std::move(built.groups.front().mesh);
}

}  // namespace vkphong::import
