#include "obj/obj_import.h"

#include "file_reference.h"
#include "default_material.h"
#include "import/json_parse.h"
#include "obj/obj_mesh.h"
#include "obj/obj_mtl.h"
#include "import/texture.h"

#include <algorithm>
#include <map>

namespace vkphong::import {
namespace {

// The names of usemtl lines no .mtl defined, each once, from tinyobjloader's warning
// "material [ 'NAME' ] not found in .mtl" (it keeps no other record of them).
std::vector<std::string> unknownMaterials(const std::string& warnings) {
    const std::string open = "material [ '", close = "' ] not found";
    std::vector<std::string> names;
    for (std::size_t at = warnings.find(open); at != std::string::npos; at = warnings.find(open, at + 1)) {
        const std::size_t start = at + open.size(), end = warnings.find(close, start);
        if (end == std::string::npos) break;
        std::string name = warnings.substr(start, end - start);
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(std::move(name));
    }
    return names;
}

class ObjImporter {
public:
    ObjImporter(const std::filesystem::path& path, const scene::ImportBudget& budget)
        : path_(path), file_(path.string()), budget_(budget), mtl_(path) {}

    ImportedModel run() {
        const ObjData data = parseObj(path_, &mtl_);
        out_.files.push_back(path_);
        for (const std::filesystem::path& f : mtl_.files()) out_.files.push_back(f);
        out_.warnings = mtl_.warnings();
        checkBudget(objTriangleCount(data));
        for (std::size_t i = 0; i < data.materials.size(); ++i) {
            out_.materials.push_back(material(data.materials[i], i));
        }
        const int known = static_cast<int>(data.materials.size());
        ObjMeshes built = buildObjMeshes(path_, data, [known](int id) { return id < known ? id : -1; });
        requireFaces(path_, built);
        addNode(built);
        for (const std::string& name : unknownMaterials(data.warnings)) {
            out_.warnings.push_back(file_ + ": usemtl " + inQuotes(name) +
                                    ": no .mtl file defines it; drawn with the default material");
        }
        for (std::string& w : objWarnings(path_, built)) out_.warnings.push_back(std::move(w));
        return std::move(out_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw ImportError(file_ + ": " + what); }

    // Counted before the faces are built, as glTF import counts its accessors.
    void checkBudget(std::size_t triangles) const {
        const scene::Limits& limits = budget_.limits;
        if (budget_.depth + 1 > scene::kMaxNodeDepth) fail("nodes nested deeper than " + std::to_string(scene::kMaxNodeDepth));
        if (budget_.nodes + 1 > limits.nodes) fail("at most " + std::to_string(limits.nodes) + " nodes are supported");
        if (triangles > limits.meshTriangles) {
            fail("at most " + std::to_string(limits.meshTriangles) + " triangles per model file are supported, got " +
                 std::to_string(triangles));
        }
        if (budget_.triangles + triangles > limits.sceneTriangles) {
            fail("at most " + std::to_string(limits.sceneTriangles) + " triangles in all meshes are supported, got " +
                 std::to_string(budget_.triangles + triangles) + " with this one");
        }
    }

    scene::Material material(const tinyobj::material_t& m, std::size_t index) {
        scene::Material out = phongFromMtl(m);
        if (!m.diffuse_texname.empty()) out.texture = scene::TextureMap{texture(m, mtl_.fileOf(index))};
        return out;
    }

    // map_Kd, relative to the .mtl file; an image two materials name is loaded once.
    std::uint32_t texture(const tinyobj::material_t& m, const std::filesystem::path& mtl) {
        const FileReference reference = resolveFileReference(mtl.parent_path(), m.diffuse_texname);
        const std::filesystem::path& image = reference.path;
        const std::pair key(image.string(), m.diffuse_texopt.clamp);
        if (const auto found = textureOf_.find(key); found != textureOf_.end()) return found->second;
        if (reference.warning) out_.warnings.push_back(mtl.string() + ": map_Kd of " + inQuotes(m.name) + ": " + *reference.warning);
        scene::Texture t;
        try {
            t = loadTextureFile(image);
        } catch (const std::runtime_error& e) {
            fail(mtl.string() + ": map_Kd of " + inQuotes(m.name) + ": " + e.what());
        }
        if (m.diffuse_texopt.clamp) t.sampler.wrapU = t.sampler.wrapV = scene::Wrap::ClampToEdge;
        const auto index = static_cast<std::uint32_t>(out_.textures.size());
        out_.textures.push_back(std::move(t));
        if (std::find(out_.files.begin(), out_.files.end(), image) == out_.files.end()) out_.files.push_back(image);
        textureOf_.emplace(key, index);
        return index;
    }

    // One node named for the file, an item of geometry per group in file order.
    void addNode(ObjMeshes& built) {
        if (budget_.geometry + built.groups.size() > budget_.limits.geometry) {
            fail("at most " + std::to_string(budget_.limits.geometry) + " geometry items are supported");
        }
        scene::Node node;
        node.name = path_.stem().string();
        for (ObjGroup& g : built.groups) {
            const std::uint32_t material = g.key >= 0 ? std::uint32_t(g.key) : defaultMaterial();
            node.geometry.push_back(scene::Geometry{static_cast<std::uint32_t>(out_.meshes.size()), material, {}});
            out_.meshNames.push_back(g.key >= 0 ? std::string("usemtl ").append(out_.materials[material].name)
                                                : std::string("faces without a material"));
            out_.triangleCount += g.mesh.indices.size() / 3;
            out_.meshes.push_back(std::move(g.mesh));
        }
        out_.geometryCount = node.geometry.size();
        out_.nodeCount = 1;
        out_.roots.push_back(std::move(node));
        out_.preorder.push_back(0);
        out_.nodesByIndex = false;  // the import names its one node
    }

    std::uint32_t defaultMaterial() {
        if (!defaultMaterial_) {
            defaultMaterial_ = static_cast<std::uint32_t>(out_.materials.size());
            out_.materials.push_back(defaultModelMaterial());
        }
        return *defaultMaterial_;
    }

    const std::filesystem::path& path_;
    std::string file_;
    scene::ImportBudget budget_;
    MtlReader mtl_;
    ImportedModel out_;
    std::map<std::pair<std::string, bool>, std::uint32_t> textureOf_;  // by image and clamping
    std::optional<std::uint32_t> defaultMaterial_;
};

}  // namespace

ImportedModel importObj(const std::filesystem::path& path, const scene::ImportBudget& budget) {
    try {
        return ObjImporter(path, budget).run();
    } catch (const ImportError&) {
        throw;
    } catch (const std::runtime_error& e) {  // io::InputFileError, the parser's and builder's: each names the file
        throw ImportError(e.what());
    }
}

}  // namespace vkphong::import
