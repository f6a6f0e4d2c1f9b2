#include "import_reader.h"

#include "import/import.h"
#include "scene/model_animation.h"

#include <algorithm>
#include <cctype>

namespace vkphong::scenefile {
namespace {

// Names listed in a message: at most this many, then how many more.
constexpr std::size_t kNamesListed = 40;

template <typename Visit>
void eachNode(std::vector<scene::Node>& nodes, Visit visit) {
    for (scene::Node& n : nodes) {
        visit(n);
        eachNode(n.children, visit);
    }
}

std::string listed(const std::vector<std::string>& names) {
    if (names.empty()) return "none";
    std::vector<std::string> shown(names.begin(), names.begin() + std::ptrdiff_t(std::min(names.size(), kNamesListed)));
    std::string out = joined(shown);
    if (names.size() > kNamesListed) out += " and " + std::to_string(names.size() - kNamesListed) + " more";
    return out;
}

// Every parameter reference in the nodes' transforms moved by `base` (the model's
// parameters now follow the scene's).
void offsetParameters(std::vector<scene::Node>& roots, std::uint32_t base) {
    const auto move = [base](scene::Value& v) {
        if (v.parameter) *v.parameter += base;
    };
    eachNode(roots, [&](scene::Node& n) {
        for (scene::TransformOp& op : n.transform) {
            for (scene::Value& v : op.vector) move(v);
            move(op.angle);
            if (op.matrix.held())  // (writing to one that is not would allocate it)
                for (scene::Value& v : op.matrix) move(v);
        }
    });
}

// Animation `spec` ("animation": N or a name) of `animations`, or an error naming them.
std::size_t chosenAnimation(const Reader& spec, const std::vector<scene::Animation>& animations) {
    std::string names;
    for (std::size_t i = 0; i < animations.size(); ++i) names += (i ? ", " : "") + std::to_string(i) + " " + import::inQuotes(animations[i].name);
    const std::string have = animations.empty() ? "the model has no animations"
                                                : "the model has " + std::to_string(animations.size()) + ": " + names;
    if (spec.json().isUnsigned()) {
        const std::size_t i = spec.json().unsignedNumber();
        if (i < animations.size()) return i;
        spec.fail("no animation " + std::to_string(i) + " (" + have + ")");
    }
    if (!spec.json().is_string()) spec.expected("an animation's index or name");
    for (std::size_t i = 0; i < animations.size(); ++i)
        if (animations[i].name == spec.string()) return i;
    spec.fail("no animation named " + import::inQuotes(spec.string()) + " (" + have + ")");
}

}  // namespace

// The model's parameters (its animated nodes' translation, rotation and scale) join the
// scene's, named "FILE:nodes[3].rotation.x" ("FILE#2:..." for the file's second import,
// whose nodes move on their own); its animations follow them. The first import's become
// Scene::modelAnimations; "animation" plays one.
void ModelImports::addAnimations(const Reader& r, const import::ImportedModel& model, std::vector<scene::Node>& roots) {
    const Reader import = r.at("import");
    const auto base = static_cast<std::uint32_t>(scene_.parameters.size());
    const int count = ++importsOf_[import.string()];
    const std::string prefix = import.string() + (count > 1 ? "#" + std::to_string(count) : "") + ":";
    for (scene::Parameter p : model.parameters) {
        p.name = prefix + p.name;
        scene_.parameters.push_back(std::move(p));
    }
    if (!model.parameters.empty()) offsetParameters(roots, base);  // only an animated model's nodes read any
    std::vector<scene::Animation> animations = model.animations;
    for (scene::Animation& a : animations)
        for (scene::Channel& c : a.channels) c.parameter += base;
    const bool first = std::exchange(firstImport_, false);
    if (first) scene_.modelAnimations = animations;
    const auto spec = r.find("animation");
    if (!spec) return;
    const std::size_t chosen = chosenAnimation(*spec, animations);
    if (first) return scene::selectModelAnimation(scene_, chosen);
    if (!scene_.animation) scene_.animation = animations[chosen];  // a later import's: played, not selectable
    else scene_.animation->channels.insert(scene_.animation->channels.end(), animations[chosen].channels.begin(),
                                           animations[chosen].channels.end());
}

void ModelImports::read(const Reader& r, scene::Node& node, int depth, const std::vector<std::size_t>& treePath,
                        LoadCounts& counts) {
    if (!sceneMaterials_) sceneMaterials_ = scene_.materials.size();  // the tree is read after the materials
    const Reader import = r.at("import");
    const bool seen = loaded_.count((folder_ / import.string()).string()) > 0;
    const Loaded& loaded = load(import, depth, counts);
    const import::ImportedModel& model = loaded.model;
    if (!seen) counts.triangles += model.triangleCount;  // a mesh counts once however often drawn
    counts.nodes += model.nodeCount;
    counts.geometry += model.geometryCount;
    counts.lights += model.lightCount;  // each import places its own lamps
    if (counts.nodes > limits_.nodes) import.fail("at most " + std::to_string(limits_.nodes) + " nodes are supported");
    if (counts.geometry > limits_.geometry) {
        import.fail("at most " + std::to_string(limits_.geometry) + " geometry items are supported");
    }
    if (counts.lights > scene::kMaxLights) {  // a second import of a file (its first was counted in the importer)
        import.fail("at most " + std::to_string(scene::kMaxLights) + " lights are supported (the scene's and the models' "
                    "together); this import brings the count to " + std::to_string(counts.lights));
    }
    std::vector<scene::Node> roots = model.roots;
    paths_.addImported(treePath, model, r.path().key("import"), seen);
    std::vector<scene::Material> materials = model.materials;
    std::vector<std::optional<std::uint32_t>> mapped(materials.size());
    if (auto m = r.find("materials")) mapped = overrides(*m, materials);
    addAnimations(r, model, roots);  // before the joints: it moves the model's parameter references
    if (auto j = r.find("joints")) applyJoints(*j, roots);
    merge(import, loaded, std::move(materials), mapped, roots);
    node.children = std::move(roots);
    const std::string prefix = r.file() + ": " + import.path().text() + ": ";
    for (const std::string& w : model.warnings) scene_.loadWarnings.push_back(prefix + w);
    if (!scene_.modelCameras) {  // the first import: its cameras' paths from the root
        scene_.modelCameras = model.cameras;
        for (std::optional<scene::ImportedCamera>& camera : *scene_.modelCameras)
            if (camera) camera->nodePath.insert(camera->nodePath.begin(), treePath.begin(), treePath.end());
    }
}

ModelImports::Loaded& ModelImports::load(const Reader& path, int depth, const LoadCounts& counts) {
    const std::string written = path.string();
    if (written.empty()) path.fail("expected a path to a .gltf, .glb or .obj file, got an empty string");
    const std::filesystem::path file = folder_ / written;
    if (const auto found = loaded_.find(file.string()); found != loaded_.end()) return found->second;
    const scene::ImportBudget budget{limits_, counts.nodes, counts.geometry, counts.triangles, depth, counts.lights};
    Loaded loaded;
    try {
        loaded.model = import::importModel(file, budget);
    } catch (const import::ImportError& e) {
        path.fail(e.what());
    }
    loaded.meshBase = static_cast<std::uint32_t>(scene_.meshes.size());
    for (std::size_t i = 0; i < loaded.model.meshes.size(); ++i) {
        scene_.meshes.push_back(std::move(loaded.model.meshes[i]));
        scene_.meshNames.push_back(written + ": " + loaded.model.meshNames[i]);
    }
    loaded.model.meshes.clear();  // moved into the scene; the rest is kept for a second import
    loaded.textureBase = static_cast<std::uint32_t>(scene_.textures.size());
    for (scene::Texture& t : loaded.model.textures) scene_.textures.push_back(std::move(t));
    loaded.model.textures.clear();
    for (const std::filesystem::path& f : loaded.model.files) {
        if (std::find(scene_.inputFiles.begin(), scene_.inputFiles.end(), f) == scene_.inputFiles.end()) {
            scene_.inputFiles.push_back(f);
        }
    }
    return loaded_.emplace(file.string(), std::move(loaded)).first->second;
}

void ModelImports::applyJoints(const Reader& joints, std::vector<scene::Node>& roots) const {
    for (const auto& member : joints.members()) {
        // Not a structured binding: clang before 16 cannot capture one in the lambda.
        const std::string& name = member.first;
        const Reader& ops = member.second;
        std::vector<scene::Node*> named;
        std::vector<std::string> names;
        eachNode(roots, [&](scene::Node& n) {
            if (n.name == name) named.push_back(&n);
            if (!n.name.empty()) names.push_back(n.name);
        });
        if (named.empty()) ops.fail("no imported node is named " + import::inQuotes(name) + " (nodes: " + listed(names) + ")");
        if (named.size() > 1) {
            ops.fail(std::to_string(named.size()) + " imported nodes are named " + import::inQuotes(name) +
                     ": a joint needs a node of its own name");
        }
        const scene::Transform t = readTransform_(ops);
        named.front()->transform.insert(named.front()->transform.end(), t.begin(), t.end());
    }
}

std::vector<std::optional<std::uint32_t>> ModelImports::overrides(const Reader& materials,
                                                                  std::vector<scene::Material>& imported) const {
    std::vector<std::optional<std::uint32_t>> mapped(imported.size());
    for (const auto& [name, spec] : materials.members()) {
        std::vector<std::size_t> matches;
        std::vector<std::string> names;
        for (std::size_t i = 0; i < imported.size(); ++i) {
            if (imported[i].name == name) matches.push_back(i);
            names.push_back(imported[i].name);
        }
        if (matches.empty()) spec.fail("the model has no material " + import::inQuotes(name) + " (materials: " + listed(names) + ")");
        if (spec.json().is_string()) {
            const std::uint32_t index = sceneMaterialIndex(scene_, *sceneMaterials_, spec);
            for (const std::size_t i : matches) mapped[i] = index;
            continue;
        }
        if (!spec.json().is_object()) spec.expected("a scene material's name or an object of ke, ka, kd, ks, shininess");
        for (const std::size_t i : matches) {
            scene::Material& m = imported[i];
            readMaterialFields(spec, m);
            if (spec.find("ka")) m.kaFollowsKd = false;
            else if (spec.find("kd")) m.ka = m.kd;  // ka follows kd unless given
        }
    }
    return mapped;
}

void ModelImports::merge(const Reader& import, const Loaded& loaded, std::vector<scene::Material> materials,
                         const std::vector<std::optional<std::uint32_t>>& mapped, std::vector<scene::Node>& roots) {
    // Only the materials some geometry uses join the scene, named "FILE:NAME".
    std::vector<std::optional<std::uint32_t>> index = mapped;
    const std::string prefix = import.string() + ":";
    eachNode(roots, [&](scene::Node& n) {
        for (scene::Geometry& g : n.geometry) {
            g.mesh += loaded.meshBase;
            std::optional<std::uint32_t>& to = index.at(g.material);
            if (!to) {
                to = static_cast<std::uint32_t>(scene_.materials.size());
                scene::Material m = materials[g.material];
                m.name = prefix + m.name;
                for (auto* map : {&m.texture, &m.emissiveMap, &m.occlusionMap, &m.normalMap}) {
                    if (*map) (*map)->texture += loaded.textureBase;
                }
                if (m.metallicRoughness) m.metallicRoughness->map.texture += loaded.textureBase;
                scene_.materials.push_back(std::move(m));
            }
            g.material = *to;
        }
    });
}

}  // namespace vkphong::scenefile
