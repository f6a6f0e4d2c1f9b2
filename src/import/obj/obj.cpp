// Wavefront OBJ as one mesh for the scene's `{"obj": path}`: every face, whatever its
// usemtl, since the scene gives the material. The mtllib files are not read, and lines
// and points are left out (one mesh is one primitive), counted in a warning.
#include "import/obj/obj.h"

#include "obj/obj_mesh.h"

#include <stdexcept>
#include <string>

namespace vkphong::import {

scene::Mesh loadObj(const std::filesystem::path& path, std::size_t maxTriangles, std::vector<std::string>* warnings) {
    const ObjData data = parseObj(path);
    if (const std::size_t triangles = objCounts(data).triangles; triangles > maxTriangles) {
        throw std::runtime_error(path.string() + ": at most " + std::to_string(maxTriangles) +
                                 " triangles per mesh are supported, got " + std::to_string(triangles));
    }
    ObjMeshes built = buildObjMeshes(path, data, [](int) { return 0; }, /*facesOnly=*/true);
    if (built.groups.empty()) {
        const bool faces = objCounts(data).triangles > 0 || data.shortFaces > 0;
        throw std::runtime_error(path.string() + (faces ? ": no faces with area in the OBJ file"
                                                        : ": the OBJ file has no faces (a scene's obj mesh draws faces only)"));
    }
    if (warnings) {
        for (std::string& w : objWarnings(path, built)) warnings->push_back(std::move(w));
    }
    return std::move(built.groups.front().mesh);
}

}  // namespace vkphong::import
