#include "gltf/gltf_import.h"

#include "gltf/gltf_accessor.h"
#include "gltf/gltf_animation.h"
#include "gltf/gltf_check.h"
#include "gltf/gltf_file.h"
#include "gltf/gltf_lights.h"
#include "gltf/gltf_material.h"
#include "gltf/gltf_material_maps.h"
#include "gltf/gltf_primitive.h"
#include "gltf/gltf_texture.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>

namespace vkphong::import {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& what) {
    throw ImportError(file + ": " + (where.empty() ? "" : where + ": ") + what);
}

std::string nodeAt(std::size_t i) { return "nodes[" + std::to_string(i) + "]"; }

// Each node's parent (-1 for none); refuses a node with two parents and any cycle.
std::vector<int> forestParents(const tinygltf::Model& model, const std::string& file) {
    const std::size_t n = model.nodes.size();
    std::vector<int> parent(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const std::vector<int>& children = model.nodes[i].children;
        for (std::size_t j = 0; j < children.size(); ++j) {
            const auto c = std::size_t(children[j]);
            const std::string where = nodeAt(i) + ".children[" + std::to_string(j) + "]";
            if (c == i) fail(file, where, "node " + std::to_string(c) + " is its own child (the node graph must be a forest)");
            if (parent[c] >= 0) {
                fail(file, where, "node " + std::to_string(c) + " already has parent " + nodeAt(std::size_t(parent[c])) +
                                      " (the node graph must be a forest)");
            }
            parent[c] = static_cast<int>(i);
        }
    }
    // Walks up from each node; meeting the walk's own trail again is a cycle.
    std::vector<std::size_t> seenBy(n, n);  // the walk that reached it first
    for (std::size_t start = 0; start < n; ++start) {
        for (std::size_t at = start; seenBy[at] == n; at = std::size_t(parent[at])) {
            seenBy[at] = start;
            if (parent[at] < 0) break;
            if (seenBy[std::size_t(parent[at])] == start) {
                fail(file, nodeAt(at), "node " + std::to_string(at) + " is its own ancestor (the node graph has a cycle)");
            }
        }
    }
    return parent;
}

// The scene's root nodes: the default scene, scene 0, or with no scenes every node
// without a parent. Each must be a root, listed once.
std::vector<int> sceneRoots(const tinygltf::Model& model, const std::vector<int>& parent, const std::string& file) {
    if (model.scenes.empty()) {
        std::vector<int> roots;
        for (std::size_t i = 0; i < parent.size(); ++i) {
            if (parent[i] < 0) roots.push_back(static_cast<int>(i));
        }
        return roots;
    }
    const std::size_t s = model.defaultScene >= 0 ? std::size_t(model.defaultScene) : 0;
    const std::vector<int>& roots = model.scenes[s].nodes;
    std::set<int> listed;
    for (std::size_t k = 0; k < roots.size(); ++k) {
        const std::string where = "scenes[" + std::to_string(s) + "].nodes[" + std::to_string(k) + "]";
        const int r = roots[k];
        if (parent[std::size_t(r)] >= 0) {
            fail(file, where, "node " + std::to_string(r) + " is a child of " + nodeAt(std::size_t(parent[std::size_t(r)])) +
                                  ", not a root");
        }
        if (!listed.insert(r).second) fail(file, where, "node " + std::to_string(r) + " is listed twice");
    }
    return roots;
}

scene::Value literal(double x) { return scene::Value{static_cast<float>(x), std::nullopt, false}; }

// A translate, scale or matrix operation of the numbers `v` (3, or 16 column-major).
scene::TransformOp literalOp(scene::TransformOp::Kind kind, const std::vector<double>& v) {
    scene::TransformOp op;
    op.kind = kind;
    if (kind == scene::TransformOp::Kind::Matrix) {
        for (std::size_t i = 0; i < op.matrix.size(); ++i) op.matrix[i] = literal(v[i]);
    } else {
        for (std::size_t i = 0; i < op.vector.size(); ++i) op.vector[i] = literal(v[i]);
    }
    return op;
}

// The quaternion (x, y, z, w), normalised, is a rotation by 2 atan2(|xyz|, w) about xyz;
// none when it is the identity.
std::optional<scene::TransformOp> rotationOp(const std::vector<double>& q, const std::string& file, const std::string& where) {
    const glm::dvec3 v(q[0], q[1], q[2]);
    if (!(glm::length(glm::dvec4(v, q[3])) > 0.0)) fail(file, where + ".rotation", "a rotation quaternion must not be zero");
    if (!(glm::length(v) > 0.0)) return std::nullopt;
    scene::TransformOp op;
    op.kind = scene::TransformOp::Kind::Rotate;
    op.angle = literal(2.0 * std::atan2(glm::length(v), q[3]) * 180.0 / std::numbers::pi);
    const glm::dvec3 axis = glm::normalize(v);
    op.vector = {literal(axis.x), literal(axis.y), literal(axis.z)};
    return op;
}

// The node's edge as the operations it reads as: matrix, or translate, rotate, scale
// (T * R * S) for the properties present, each multiplied on the right.
scene::Transform edgeOf(const tinygltf::Node& n, const std::string& file, const std::string& where) {
    if (n.matrix.size() == 16) return {literalOp(scene::TransformOp::Kind::Matrix, n.matrix)};
    scene::Transform t;
    if (n.translation.size() == 3) t.push_back(literalOp(scene::TransformOp::Kind::Translate, n.translation));
    if (n.rotation.size() == 4) {
        if (auto r = rotationOp(n.rotation, file, where)) t.push_back(*r);
    }
    if (n.scale.size() == 3) t.push_back(literalOp(scene::TransformOp::Kind::Scale, n.scale));
    return t;
}

class Importer {
public:
    Importer(GltfFile&& file, const std::filesystem::path& path, const scene::ImportBudget& budget)
        : gltf_(std::move(file)), model_(gltf_.model), file_(path.string()), budget_(budget),
          reader_(model_, file_) {}

    ImportedModel run() {
        out_.files = gltf_.files;
        out_.warnings = gltf_.warnings;
        for (std::size_t i = 0; i < model_.materials.size(); ++i) out_.materials.push_back(material(i));
        out_.cameras.resize(model_.cameras.size());
        const std::vector<int> parent = forestParents(model_, file_);
        for (const int r : sceneRoots(model_, parent, file_)) {
            path_.push_back(out_.roots.size());
            out_.roots.push_back(node(std::size_t(r), budget_.depth + 1));
            path_.pop_back();
        }
        out_.animations = animations_.read();
        addWarnings();
        return std::move(out_);
    }

private:
    scene::Material material(std::size_t i) {
        const tinygltf::Material& m = model_.materials[i];
        const std::string where = "materials[" + std::to_string(i) + "]";
        scene::Material out = phongFromGltf(m, m.name.empty() ? where : m.name);
        maps_.add(m, where, out);
        return out;
    }

    scene::Node node(std::size_t index, int depth) {
        const tinygltf::Node& n = model_.nodes[index];
        const std::string where = nodeAt(index);
        if (depth > scene::kMaxNodeDepth) fail(file_, where, "nodes nested deeper than " + std::to_string(scene::kMaxNodeDepth));
        if (budget_.nodes + ++out_.nodeCount > budget_.limits.nodes) {
            fail(file_, where, "at most " + std::to_string(budget_.limits.nodes) + " nodes are supported");
        }
        out_.preorder.push_back(index);
        scene::Node out;
        out.name = n.name;
        out.transform = animations_.animates(index) ? animations_.edge(n, index, out_.parameters) : edgeOf(n, file_, where);
        if (n.mesh >= 0) addGeometry(std::size_t(n.mesh), out);
        if (n.skin >= 0) ++skinned_;
        if (n.camera >= 0) noteCamera(std::size_t(n.camera), where);
        if (const auto light = nodeLightIndex(n)) addLight(*light, out, where);
        for (std::size_t k = 0; k < n.children.size(); ++k) {
            path_.push_back(k);
            out.children.push_back(node(std::size_t(n.children[k]), depth + 1));
            path_.pop_back();
        }
        return out;
    }

    void noteCamera(std::size_t c, const std::string& where) {
        if (out_.cameras[c]) return;  // the first node in traversal order places it
        const tinygltf::Camera& camera = model_.cameras[c];
        scene::ImportedCamera imported;
        imported.nodePath = path_;
        imported.node = where;
        imported.orthographic = camera.type == "orthographic";
        if (imported.orthographic) {  // glTF requires zfar here
            imported.height = static_cast<float>(2.0 * camera.orthographic.ymag);
            imported.near = static_cast<float>(camera.orthographic.znear);
            imported.far = static_cast<float>(camera.orthographic.zfar);
        } else {
            imported.fovy = static_cast<float>(camera.perspective.yfov * 180.0 / std::numbers::pi);
            imported.near = static_cast<float>(camera.perspective.znear);
            if (camera.perspective.zfar > 0.0) imported.far = static_cast<float>(camera.perspective.zfar);
        }
        out_.cameras[c] = imported;
    }

    // Counted against the 8-light limit with what the scene holds already, so the
    // message names the glTF node that passes it.
    void addLight(std::size_t light, scene::Node& node, const std::string& where) {
        if (budget_.lights + ++out_.lightCount > scene::kMaxLights) {
            fail(file_, where + ".extensions.KHR_lights_punctual.light",
                 "at most " + std::to_string(scene::kMaxLights) + " lights are supported (the scene's and the models' together); "
                 "this is light " + std::to_string(budget_.lights + out_.lightCount));
        }
        const tinygltf::Light& l = model_.lights[light];
        if (l.range > 0.0) rangesIgnored_.insert(light);
        node.lights.push_back(lightFromGltf(l));
    }

    void addGeometry(std::size_t mesh, scene::Node& node) {
        const tinygltf::Mesh& m = model_.meshes[mesh];
        for (std::size_t k = 0; k < m.primitives.size(); ++k) {
            const tinygltf::Primitive& p = m.primitives[k];
            const std::string where = "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(k) + "]";
            if (budget_.geometry + ++out_.geometryCount > budget_.limits.geometry) {
                fail(file_, where, "at most " + std::to_string(budget_.limits.geometry) + " geometry items are supported");
            }
            scene::Geometry g;
            g.mesh = meshIndex(mesh, k, where);
            g.material = p.material >= 0 ? std::uint32_t(p.material) : defaultMaterial();
            node.geometry.push_back(g);
        }
    }

    // The mesh made of primitive k of glTF mesh `mesh`, built on first use.
    std::uint32_t meshIndex(std::size_t mesh, std::size_t k, const std::string& where) {
        const auto key = std::make_pair(mesh, k);
        if (const auto found = meshOf_.find(key); found != meshOf_.end()) return found->second;
        const tinygltf::Primitive& p = model_.meshes[mesh].primitives[k];
        countTriangles(triangleCount(reader_, p), where);
        PrimitiveMesh built = primitiveMesh(reader_, p, where);
        built.mesh.twoSided = p.material >= 0 && model_.materials[std::size_t(p.material)].doubleSided;
        repairedNormals_ += built.repairedNormals;
        droppedTriangles_ += built.droppedTriangles;
        if (!p.targets.empty()) morphed_.insert(mesh);
        out_.meshes.push_back(std::move(built.mesh));
        out_.meshNames.push_back(where);
        const auto index = static_cast<std::uint32_t>(out_.meshes.size() - 1);
        meshOf_.emplace(key, index);
        return index;
    }

    // Counted from the accessors before the primitive is read, so a huge one is refused
    // before its memory is spent.
    void countTriangles(std::size_t triangles, const std::string& where) {
        out_.triangleCount += triangles;
        if (out_.triangleCount > budget_.limits.meshTriangles) {
            fail(file_, where, "at most " + std::to_string(budget_.limits.meshTriangles) +
                                   " triangles per model file are supported, got " + std::to_string(out_.triangleCount) +
                                   " with this primitive");
        }
        if (budget_.triangles + out_.triangleCount > budget_.limits.sceneTriangles) {
            fail(file_, where, "at most " + std::to_string(budget_.limits.sceneTriangles) +
                                   " triangles in all meshes are supported, got " +
                                   std::to_string(budget_.triangles + out_.triangleCount) + " with this one");
        }
    }

    std::uint32_t defaultMaterial() {
        if (!defaultMaterial_) {
            defaultMaterial_ = static_cast<std::uint32_t>(out_.materials.size());
            out_.materials.push_back(defaultModelMaterial());
        }
        return *defaultMaterial_;
    }

    void addWarnings() {
        for (std::string& w : animations_.warnings()) out_.warnings.push_back(std::move(w));
        if (skinned_) {
            out_.warnings.push_back(file_ + ": " + std::to_string(skinned_) + (skinned_ == 1 ? " node is" : " nodes are") +
                                    " skinned: drawn in the bind pose (skins are not supported)");
        }
        if (!morphed_.empty()) {
            out_.warnings.push_back(file_ + ": " + std::to_string(morphed_.size()) +
                                    (morphed_.size() == 1 ? " mesh has" : " meshes have") +
                                    " morph targets: drawn as the base mesh (morph targets are not supported)");
        }
        maps_.addWarnings();
        for (const std::string& extension : model_.extensionsUsed) {
            const auto listed = [&](const auto& list) {
                return std::find(std::begin(list), std::end(list), extension) != std::end(list);
            };
            if (listed(kSupportedGltfExtensions) || listed(kHarmlessGltfExtensions)) continue;
            out_.warnings.push_back(file_ + ": extension " + extension + " is not supported: ignored (drawn as without it)");
        }
        if (!rangesIgnored_.empty()) {
            out_.warnings.push_back(file_ + ": " + std::to_string(rangesIgnored_.size()) +
                                    (rangesIgnored_.size() == 1 ? " light has" : " lights have") +
                                    " a range: ignored (the inverse-square falloff goes on past it)");
        }
        if (droppedTriangles_) {
            out_.warnings.push_back(file_ + ": " + std::to_string(droppedTriangles_) +
                                    (droppedTriangles_ == 1 ? " triangle indexes" : " triangles index") +
                                    " past their primitive's vertices: dropped");
        }
        if (repairedNormals_) {
            out_.warnings.push_back(file_ + ": " + std::to_string(repairedNormals_) +
                                    " vertex normals of zero length or not finite: replaced by their triangles' normals");
        }
    }

    GltfFile gltf_;
    const tinygltf::Model& model_;
    std::string file_;
    scene::ImportBudget budget_;
    AccessorReader reader_;
    GltfAnimations animations_{model_, reader_, file_};
    ImportedModel out_;
    GltfTextures textures_{model_, file_, out_.textures, out_.warnings};
    MaterialMaps maps_{textures_, file_, out_.warnings};
    std::vector<std::size_t> path_;  // child indices down to the node being built
    std::map<std::pair<std::size_t, std::size_t>, std::uint32_t> meshOf_;
    std::optional<std::uint32_t> defaultMaterial_;
    std::set<std::size_t> morphed_, rangesIgnored_;
    std::size_t skinned_ = 0, repairedNormals_ = 0, droppedTriangles_ = 0;
};

}  // namespace

ImportedModel importGltf(const std::filesystem::path& path, const scene::ImportBudget& budget) {
    GltfFile file;
    try {
        file = readGltfFile(path);
    } catch (const ImportError&) {
        throw;
    } catch (const std::runtime_error& e) {  // io, JSON syntax, checks: each names the file
        throw ImportError(e.what());
    }
    try {
        return Importer(std::move(file), path, budget).run();
    } catch (const ImportError&) {
        throw;
    } catch (const std::runtime_error& e) {  // the accessor and primitive readers' messages
        throw ImportError(e.what());
    }
}

}  // namespace vkphong::import
