#include "obj/obj_import.h"

#include "default_material.h"
#include "file_reference.h"
#include "import/quoted.h"
#include "import/texture.h"
#include "io/input_file.h"
#include "obj/obj_mesh.h"
#include "obj/obj_mtl.h"

#include <algorithm>
#include <map>

namespace vkphong::import {
namespace {

// A file of bare v lines (a scanner's point cloud) draws its vertices as points, as
// assimp does, rather than nothing.
bool drawVerticesAsPoints(ObjData& data) {
    const std::size_t n = data.positions.size() / 3;
    if (!data.runs.empty() || data.shortFaces + data.shortLines > 0 || n == 0) return false;
    data.runs.push_back({0, scene::Primitive::Points, -1});
    data.counts.push_back(static_cast<std::uint32_t>(n));
    for (std::size_t i = 0; i < n; ++i) data.corners.push_back({static_cast<std::int32_t>(i), -1, -1});
    return true;
}

std::string quotedList(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& name : names) out.append(out.empty() ? "" : ", ").append(inQuotes(name));
    return out;
}

class ObjImporter {
public:
    ObjImporter(const std::filesystem::path& path, const scene::ImportBudget& budget)
        : path_(path), file_(path.string()), budget_(budget) {}

    ImportedModel run() {
        ObjData data = parseObj(path_);
        out_.files.push_back(path_);
        if (drawVerticesAsPoints(data)) {
            out_.warnings.push_back(file_ + ": no faces, lines or points; its " + std::to_string(data.counts[0]) +
                                    " vertices are drawn as points");
        }
        const MtlLibraries libraries = readMtlLibraries(path_, data.libraries);
        out_.files.insert(out_.files.end(), libraries.files.begin(), libraries.files.end());
        out_.warnings.insert(out_.warnings.end(), libraries.warnings.begin(), libraries.warnings.end());
        checkBudget(objCounts(data));
        for (std::size_t i = 0; i < libraries.materials.size(); ++i) {
            out_.materials.push_back(material(libraries.materials[i], libraries.libraryOf[i]));
        }
        const std::vector<int> known = materialIndices(data, libraries);
        ObjMeshes built = buildObjMeshes(path_, data, [&known](int id) { return id >= 0 ? known[std::size_t(id)] : -1; });
        requireElements(path_, data, built);
        addNode(built);
        for (std::string& w : objWarnings(path_, built)) out_.warnings.push_back(std::move(w));
        return std::move(out_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw ImportError(file_ + ": " + what); }

    // Each usemtl name's material (the first newmtl of that name), -1 for none. The
    // names no library defines are one warning each, or all one with the first missing
    // library's (that is why they are missing).
    std::vector<int> materialIndices(const ObjData& data, const MtlLibraries& libraries) {
        std::vector<int> out;
        std::vector<std::string> unknown;
        for (const std::string& name : data.materials) {
            const auto found = std::find_if(libraries.materials.begin(), libraries.materials.end(),
                                            [&](const MtlMaterial& m) { return m.phong.name == name; });
            out.push_back(found == libraries.materials.end() ? -1 : int(found - libraries.materials.begin()));
            if (out.back() < 0 && !name.empty()) unknown.push_back(name);  // "usemtl" alone names nothing to warn of
        }
        const std::string tail = " drawn with the default material";
        for (std::size_t i = 0; i < libraries.missing.size(); ++i) {
            const bool first = i == 0 && !unknown.empty();
            out_.warnings.push_back(libraries.missing[i] + (first ? "; usemtl " + quotedList(unknown) + tail : ""));
        }
        if (libraries.missing.empty()) {
            for (const std::string& name : unknown) {
                out_.warnings.push_back(file_ + ": usemtl " + inQuotes(name) + ": no .mtl file defines it;" + tail);
            }
        }
        return out;
    }

    // Counted before the elements are built, as glTF import counts its accessors; a
    // segment or a point counts as a triangle (it costs at most a triangle's vertices).
    void checkBudget(const ObjCounts& counts) const {
        const std::size_t triangles = counts.triangles + counts.segments + counts.points;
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

    scene::Material material(const MtlMaterial& m, const std::filesystem::path& mtl) {
        scene::Material out = m.phong;
        if (m.mapKd.empty()) return out;
        if (const std::optional<std::uint32_t> t = texture(m, mtl)) {
            out.texture = scene::TextureMap{*t};
            out.texture->uvTransform = m.uvTransform;
        }
        return out;
    }

    // map_Kd, relative to the .mtl file; an image two materials name is loaded once. One
    // that is missing or does not decode is a warning: the material draws untextured.
    std::optional<std::uint32_t> texture(const MtlMaterial& m, const std::filesystem::path& mtl) {
        const FileReference reference = resolveFileReference(mtl.parent_path(), m.mapKd, true);
        const std::filesystem::path& image = reference.path;
        const std::pair key(image.string(), m.clamp);
        if (const auto found = textureOf_.find(key); found != textureOf_.end()) return found->second;
        const std::string where = mtl.string() + ":" + std::to_string(m.mapLine) + ": map_Kd of " + inQuotes(m.phong.name) + ": ";
        if (reference.warning) out_.warnings.push_back(where + *reference.warning);
        std::optional<scene::Texture> t = loadImage(image, where);
        textureOf_.emplace(key, t ? std::optional(std::uint32_t(out_.textures.size())) : std::nullopt);
        if (!t) return std::nullopt;
        if (m.clamp) t->sampler.wrapU = t->sampler.wrapV = scene::Wrap::ClampToEdge;
        out_.textures.push_back(std::move(*t));
        if (std::find(out_.files.begin(), out_.files.end(), image) == out_.files.end()) out_.files.push_back(image);
        return std::uint32_t(out_.textures.size() - 1);
    }

    // Not there, or not an image: a warning. There but not a regular file, too large,
    // outside --confine, over the texture budget: refused, as every input is.
    std::optional<scene::Texture> loadImage(const std::filesystem::path& image, const std::string& where) {
        const std::string untextured = "; the material is drawn untextured";
        try {
            if (isMissingInput(image)) {
                out_.warnings.push_back(where + image.string() + ": No such file or directory" + untextured);
                return std::nullopt;
            }
            return loadTextureFile(image);
        } catch (const UndecodableImage& e) {
            out_.warnings.push_back(where + e.what() + untextured);
            return std::nullopt;
        } catch (const std::runtime_error& e) {
            fail(where + e.what());
        }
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
            out_.meshNames.push_back(meshName(g));
            out_.triangleCount += g.mesh.indices.size() / primitiveSize(g.mesh.primitive);
            out_.meshes.push_back(std::move(g.mesh));
        }
        out_.geometryCount = node.geometry.size();
        out_.nodeCount = 1;
        out_.roots.push_back(std::move(node));
        out_.preorder.push_back(0);
        out_.nodesByIndex = false;  // the import names its one node
    }

    static std::size_t primitiveSize(scene::Primitive p) {
        return p == scene::Primitive::Triangles ? 3 : p == scene::Primitive::Lines ? 2 : 1;
    }

    // "usemtl red", "faces without a material"; "usemtl red: lines", "points without a material".
    std::string meshName(const ObjGroup& g) const {
        const scene::Primitive p = g.mesh.primitive;
        const char* kind = p == scene::Primitive::Triangles ? "faces" : p == scene::Primitive::Lines ? "lines" : "points";
        if (g.key < 0) return std::string(kind) + " without a material";
        std::string name = "usemtl " + out_.materials[std::size_t(g.key)].name;
        return p == scene::Primitive::Triangles ? name : name + ": " + kind;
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
    ImportedModel out_;
    std::map<std::pair<std::string, bool>, std::optional<std::uint32_t>> textureOf_;  // by image and clamping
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
