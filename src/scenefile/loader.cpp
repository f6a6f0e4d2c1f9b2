// The scene file contract (docs/scene_format.md), read strictly. Choices beyond the contract:
//  - Required: format, camera.eye/center/up, root, and in each light type and to_light,
//    in each parameter value, in each geometry mesh and material. Everything else is
//    optional with these defaults: color "linear"; camera fovy 45, near 0.1, far 100; background and
//    lighting.ambient [0, 0, 0]; no lights; light intensity [1, 1, 1]; no parameters;
//    no materials; material ke, ka, kd, ks [0, 0, 0] and shininess 1; a node with no
//    name, transform, geometry or children.
//  - Unknown keys are refused with their path (a typo like "materail" must not pass
//    silently), except comments: a key starting with "_", or the key "comment", is
//    ignored anywhere, including among parameter and material names.
//  - A parameter's value outside [min, max], or min > max, is an error (only --set
//    clamps). Parameter names must not be empty, start with "-" or contain "=".
//  - Numbers must fit a 32-bit float; 1e999 is refused by the JSON parser itself.
//  - A key given twice in one object is refused (json_parse.cpp); comment keys may repeat.
//  - A rotation axis of three literal zeros is refused here; one made of parameters is
//    checked at traversal (rotation() throws std::invalid_argument).
//  - Files are read with io::readInputFile: regular files within the input size limit.
//  - Node depth, node and geometry counts and triangles are limited (Limits).
#include "scenefile/loader.h"

#include "import/json_parse.h"
#include "import/obj/obj.h"
#include "animation_reader.h"
#include "camera_reader.h"
#include "light_reader.h"
#include "fast_document.h"
#include "import_reader.h"
#include "json_reader.h"
#include "two_parses.h"

#include "io/huge_pages.h"
#include "io/input_file.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace vkphong::scenefile {
namespace {

constexpr std::string_view kFormat = "vkphong-scene/1";

// Builds the Scene from the document; resolves names (parameters, materials, meshes)
// to indices as it goes, so parameters and materials are read before the tree.
class SceneReader {
public:
    SceneReader(const std::filesystem::path& origin, const scene::Limits& limits)
        : file_(origin.string()), folder_(origin.parent_path()), limits_(limits) {
        scene_.file = origin;
    }

    scene::Scene read(JsonValue document) {
        const Reader top(document, file_);
        top.fields({"format", "color", "camera", "background", "lighting", "parameters", "materials", "animation", "root"});
        readFormat(top.at("format"));
        const Reader camera = top.at("camera");
        if (!placedAfterTree(camera)) scene_.camera = readLookAtCamera(camera);
        if (auto r = top.find("color"))
            scene_.color = r->choice<scene::ColorEncoding>(
                "colour encoding", {{"linear", scene::ColorEncoding::Linear}, {"srgb", scene::ColorEncoding::Srgb}});
        if (auto r = top.find("background")) scene_.background = r->colour();
        if (auto r = top.find("lighting")) readLighting(*r);
        if (auto r = top.find("parameters")) readParameters(*r);
        if (auto r = top.find("materials")) readMaterials(*r);
        if (auto r = top.find("animation")) scene_.animation = readAnimation(*r, scene_.parameters);
        scene_.root = readNode(top.at("root"), 1);
        if (placedAfterTree(camera)) scene_.camera = readPlacedCamera(camera, scene_);
        return std::move(scene_);
    }

    NodePaths takePaths() {
        paths_.nameFileNodes();  // the nodes readNode read, by their place (readNode's paths)
        return std::move(paths_);
    }

private:
    static void readFormat(const Reader& r) {
        const std::string format = r.string();
        if (format != kFormat) {
            r.fail("unsupported format " + import::inQuotes(format) + " (expected " + import::inQuotes(kFormat) + ")");
        }
    }

    void readLighting(const Reader& r) {
        r.fields({"ambient", "lights"});
        if (auto a = r.find("ambient")) scene_.ambient = readIntensity(*a);
        if (auto lights = r.find("lights")) {
            for (const Reader& light : lights->items()) {
                scene_.lights.push_back(readLight(light));
                countLight(light);
            }
        }
    }

    // The 8-light limit counts the scene's and the nodes' lights, in file order.
    void countLight(const Reader& light) {
        if (++counts_.lights > scene::kMaxLights) {
            light.fail("at most " + std::to_string(scene::kMaxLights) + " lights are supported (lighting.lights and the "
                       "nodes' lights together); this is light " + std::to_string(counts_.lights));
        }
    }

    void readParameters(const Reader& r) {
        for (const auto& [name, p] : r.members()) {
            if (name.empty() || name.front() == '-' || name.find('=') != std::string::npos) {
                p.fail("a parameter name must not be empty, start with \"-\" or contain \"=\"");
            }
            p.fields({"value", "min", "max"});
            scene::Parameter param{name, p.at("value").number(), std::nullopt, std::nullopt};
            if (auto m = p.find("min")) param.min = m->number();
            if (auto m = p.find("max")) param.max = m->number();
            if (param.min && param.max && *param.min > *param.max) {
                p.at("min").fail("min " + shortest(*param.min) + " is greater than max " + shortest(*param.max));
            }
            if (param.min && param.value < *param.min) {
                p.at("value").fail("value " + shortest(param.value) + " is below min " + shortest(*param.min));
            }
            if (param.max && param.value > *param.max) {
                p.at("value").fail("value " + shortest(param.value) + " is above max " + shortest(*param.max));
            }
            scene_.parameters.push_back(std::move(param));
        }
    }

    void readMaterials(const Reader& r) {
        for (const auto& [name, m] : r.members()) {
            scene::Material material;
            material.name = name;
            readMaterialFields(m, material);
            scene_.materials.push_back(std::move(material));
        }
        sceneMaterials_ = scene_.materials.size();
    }

    scene::Node readNode(const Reader& r, int depth) {
        if (depth > scene::kMaxNodeDepth) r.fail("nodes nested deeper than " + std::to_string(scene::kMaxNodeDepth));
        if (++counts_.nodes > limits_.nodes) r.fail("at most " + std::to_string(limits_.nodes) + " nodes are supported");
        const auto [import, name, transform, geometry, lights, children] =
            r.findEach({"import", "name", "transform", "geometry", "lights", "children"});
        if (import) r.fields({"name", "transform", "geometry", "lights", "import", "joints", "materials", "animation"});
        else r.fields({"name", "transform", "geometry", "lights", "children"});
        scene::Node node;
        if (name) node.name = name->string();
        if (transform) node.transform = readTransform(*transform);
        if (geometry) geometry->eachItem([&](const Reader& item) { node.geometry.push_back(readGeometry(item)); });
        if (lights) {
            for (const Reader& light : lights->items()) {
                node.lights.push_back(readLight(light));
                countLight(light);
            }
        }
        if (import) imports_.read(r, node, depth, treePath_, counts_);
        if (children) {
            // One child's Reader at a time: a vector of them all was 12 MB for a
            // 100,000-node grid, written once and thrown away.
            if (!children->json().is_array()) children->expected("an array");
            node.children.reserve(children->json().size());  // no moves of the nodes read so far
            io::adviseHugePages(node.children);                // 13 MB for 100,000 children
            children->eachItem([&](const Reader& item) {
                treePath_.push_back(node.children.size());
                node.children.push_back(readNode(item, depth + 1));
                treePath_.pop_back();
            });
        }
        return node;
    }

    scene::Geometry readGeometry(const Reader& r) {
        if (++counts_.geometry > limits_.geometry) {
            r.fail("at most " + std::to_string(limits_.geometry) + " geometry items are supported");
        }
        r.fields({"mesh", "material", "transform"});
        const auto [mesh, material, transform] = r.findEach({"mesh", "material", "transform"});
        scene::Geometry g;
        g.mesh = readMesh(mesh ? *mesh : r.at("mesh"));  // at() for its message
        g.material = readMaterialName(material ? *material : r.at("material"));
        if (transform) g.transform = readTransform(*transform);
        return g;
    }

    std::uint32_t readMesh(const Reader& r) {
        if (r.json().is_string()) {
            const std::string name = r.string();
            return meshIndex(r, "builtin:" + name, name, [&] {
                if (auto mesh = scene::builtinMesh(name)) return *std::move(mesh);
                r.fail("unknown mesh " + import::inQuotes(name) +
                       " (built-in: box, plane, sphere, cylinder, or {\"obj\": path})");
            });
        }
        if (!r.json().is_object()) r.expected("a mesh name or {\"obj\": path}");
        r.fields({"obj"});
        const Reader obj = r.at("obj");
        const std::string path = obj.string();
        if (path.empty()) obj.fail("expected a path to an OBJ file, got an empty string");
        return meshIndex(r, "obj:" + path, path, [&] {
            try {
                std::vector<std::string> warnings;
                scene::Mesh mesh = import::loadObj(folder_ / path, limits_.meshTriangles, &warnings);
                scene_.inputFiles.push_back(folder_ / path);
                const std::string prefix = obj.file() + ": " + obj.path().text() + ": ";
                for (const std::string& w : warnings) scene_.loadWarnings.push_back(prefix + w);
                return mesh;
            } catch (const std::runtime_error& e) {  // io::InputFileError among them
                obj.fail(e.what());
            }
        });
    }

    // The index of the mesh under `key`, loading it with `make` on first use; `r` is
    // where the file first uses it.
    template <typename Make>
    std::uint32_t meshIndex(const Reader& r, const std::string& key, const std::string& name, Make make) {
        if (const auto found = meshes_.find(key); found != meshes_.end()) return found->second;
        scene_.meshes.push_back(make());
        countTriangles(r, scene_.meshes.back());
        scene_.meshNames.push_back(name);
        const auto index = static_cast<std::uint32_t>(scene_.meshes.size() - 1);
        meshes_.emplace(key, index);
        return index;
    }

    // Points and lines count one each, as the renderer counts its primitives.
    void countTriangles(const Reader& r, const scene::Mesh& mesh) {
        const std::size_t perPrimitive = mesh.primitive == scene::Primitive::Lines    ? 2
                                         : mesh.primitive == scene::Primitive::Points ? 1
                                                                                      : 3;
        counts_.triangles += mesh.indices.size() / perPrimitive;
        if (counts_.triangles > limits_.sceneTriangles) {
            r.fail("at most " + std::to_string(limits_.sceneTriangles) +
                   " triangles in all meshes are supported, got " + std::to_string(counts_.triangles) + " with this one");
        }
    }

    std::uint32_t readMaterialName(const Reader& r) const {
        return sceneMaterialIndex(scene_, sceneMaterials_, r);
    }

    scene::Transform readTransform(const Reader& r) const {
        scene::Transform t;
        if (r.json().is_array()) t.reserve(r.json().size());
        r.eachItem([&](const Reader& op) { t.push_back(readOp(op)); });
        return t;
    }

    scene::TransformOp readOp(const Reader& r) const {
        if (!r.json().is_object()) r.expected("an object like {\"translate\": [x, y, z]}");
        std::size_t count = 0;
        std::string_view kind;  // the document's
        std::optional<Reader> only;
        r.eachMember([&](std::string_view key, const Reader& value) {
            ++count;
            kind = key;
            only = value;
        });
        if (count != 1) {
            std::vector<std::string> keys;
            for (const auto& [key, value] : r.members()) keys.push_back(key);
            r.fail("expected exactly one of translate, rotate, scale, matrix; got " +
                   (keys.empty() ? std::string("none") : joined(keys)));
        }
        const Reader& arg = *only;
        scene::TransformOp op;
        if (kind == "translate" || kind == "scale") {
            op.kind = kind == "translate" ? scene::TransformOp::Kind::Translate : scene::TransformOp::Kind::Scale;
            op.vector = readValues3(arg);
        } else if (kind == "rotate") {
            readRotate(arg, op);
        } else if (kind == "matrix") {
            op.kind = scene::TransformOp::Kind::Matrix;
            arg.eachItem(16, "values (a column-major 4x4 matrix)",
                         [&](std::size_t i, const Reader& v) { op.matrix[i] = readValue(v); });
        } else {
            arg.fail("unknown transform (expected translate, rotate, scale or matrix)");
        }
        return op;
    }

    void readRotate(const Reader& r, scene::TransformOp& op) const {
        r.fields({"angle", "axis"});
        const auto [angle, axisFound] = r.findEach({"angle", "axis"});
        op.kind = scene::TransformOp::Kind::Rotate;
        op.angle = readValue(angle ? *angle : r.at("angle"));  // at() for its message
        const Reader axis = axisFound ? *axisFound : r.at("axis");
        op.vector = readValues3(axis);
        const bool literalZero = std::all_of(op.vector.begin(), op.vector.end(),
                                             [](const scene::Value& v) { return !v.parameter && v.number == 0.0f; });
        if (literalZero) axis.fail("axis must not be zero");
    }

    std::array<scene::Value, 3> readValues3(const Reader& r) const {
        std::array<scene::Value, 3> v;
        r.eachItem(3, "values", [&](std::size_t i, const Reader& x) { v[i] = readValue(x); });
        return v;
    }

    // A number, or a parameter name optionally prefixed with "-".
    scene::Value readValue(const Reader& r) const {
        if (r.json().is_number()) return scene::Value{r.number(), std::nullopt, false};
        if (!r.json().is_string()) r.expected("a number or a parameter name");
        const std::string text = r.string();
        const bool negate = text.starts_with('-');
        const std::string name = negate ? text.substr(1) : text;
        for (std::size_t i = 0; i < scene_.parameters.size(); ++i) {
            if (scene_.parameters[i].name == name) return scene::Value{0.0f, static_cast<std::uint32_t>(i), negate};
        }
        std::vector<std::string> names;
        for (const scene::Parameter& p : scene_.parameters) names.push_back(p.name);
        r.fail("unknown parameter " + import::inQuotes(name) + " (parameters: " + (names.empty() ? "none" : joined(names)) +
               ")");
    }

    std::string file_;
    std::filesystem::path folder_;
    scene::Limits limits_;
    scene::Scene scene_;
    std::map<std::string, std::uint32_t> meshes_;  // "builtin:box" / "obj:path" -> index
    LoadCounts counts_;                            // read so far, against limits_
    std::size_t sceneMaterials_ = 0;               // the scene's own; imported ones follow
    std::vector<std::size_t> treePath_;            // child indices down to the node being read
    NodePaths paths_;                              // the imported nodes' JSON paths (the file's are by place)
    ModelImports imports_{scene_, paths_, folder_, limits_, [this](const Reader& t) { return readTransform(t); }};
};

// The scene file's text; a file that is not regular or too large is refused unread. As
// io::readInputFile reads it, with room for kFastPadding bytes after it: the fast parse
// then reads it where it is, not a copy.
std::string readSceneFile(const std::filesystem::path& file) {
    std::string text;
    try {
        io::readInputFileInPieces(file, [&text](std::string_view piece, std::uint64_t size) {
            if (text.empty()) {
                text.reserve(std::size_t(size) + kFastPadding);
                io::adviseHugePages(text.data(), text.capacity());
            }
            text.append(piece);
        });
    } catch (const io::InputFileError& e) {
        throw import::SceneError(e.what());
    }
    return text;
}

scene::Scene parseText(std::string_view json, bool padded, const std::filesystem::path& origin,
                       const scene::Limits& limits, NodePaths* paths) {
    if (std::optional<scene::Scene> scene = parseSceneFast(json, origin, limits, paths, padded)) return *std::move(scene);
    return parseSceneChecked(json, origin, limits, paths);
}

}  // namespace

scene::Scene loadScene(const std::filesystem::path& file, const scene::Limits& limits, NodePaths* paths) {
    const std::string text = readSceneFile(file);
    scene::Scene scene = parseText(text, text.capacity() - text.size() >= kFastPadding, file, limits, paths);
    scene.inputFiles.insert(scene.inputFiles.begin(), file);
    return scene;
}

// The fast parse refuses any problem (FastPathRefused from a Reader, or another error
// the same reading would raise again): the nlohmann parse then reads the file again and
// alone says what is wrong, so every message is the one it always was.
std::optional<scene::Scene> parseSceneFast(std::string_view json, const std::filesystem::path& origin,
                                           const scene::Limits& limits, NodePaths* paths, bool padded) {
    const FastDocument document(json, padded);
    if (!document.root()) return std::nullopt;
    try {
        SceneReader reader(origin, limits);
        scene::Scene scene = reader.read(*document.root());
        if (paths) *paths = reader.takePaths();
        return scene;
    } catch (...) {
        return std::nullopt;
    }
}

scene::Scene parseSceneChecked(std::string_view json, const std::filesystem::path& origin, const scene::Limits& limits,
                               NodePaths* paths) {
    const import::Json document = import::parseJson(json, origin.string());
    SceneReader reader(origin, limits);
    scene::Scene scene = reader.read(JsonValue(document));
    if (paths) *paths = reader.takePaths();
    return scene;
}

scene::Scene parseScene(std::string_view json, const std::filesystem::path& origin, const scene::Limits& limits, NodePaths* paths) {
    return parseText(json, false, origin, limits, paths);
}

std::optional<std::string> setParameter(const scene::Scene& scene, scene::Pose& pose, std::string_view name,
                                        float value) {
    for (std::size_t i = 0; i < scene.parameters.size(); ++i) {
        const scene::Parameter& p = scene.parameters[i];
        if (p.name != name) continue;
        if (!std::isfinite(value)) throw AssignmentError(std::string(name), "value must be a finite number");
        const float set = pose.parameters.at(i) = p.clamped(value);
        if (set > value) return "clamped to min " + shortest(*p.min);
        if (set < value) return "clamped to max " + shortest(*p.max);
        return std::nullopt;
    }
    std::vector<std::string> names;
    for (const scene::Parameter& p : scene.parameters) names.push_back(p.name);
    throw AssignmentError(std::string(name),
                          "unknown parameter (parameters: " + (names.empty() ? "none" : joined(names)) + ")");
}

std::optional<std::string> setParameter(scene::Scene& scene, std::string_view name, float value) {
    scene::Pose pose = scene::filePose(scene);
    std::optional<std::string> note = setParameter(scene, pose, name, value);
    for (std::size_t i = 0; i < scene.parameters.size(); ++i) scene.parameters[i].value = pose.parameters[i];
    return note;
}

std::pair<std::string, float> parseAssignment(std::string_view text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos || eq == 0) {
        throw AssignmentError("\"" + std::string(text) + "\"", "expected NAME=VALUE");
    }
    const AssignmentError notANumber(std::string(text), "the value must be a finite number");
    std::string_view number = text.substr(eq + 1);
    const bool plus = number.starts_with('+');
    if (plus) number.remove_prefix(1);  // from_chars refuses a leading "+"
    if (number.empty() || (plus && number.starts_with('-'))) throw notANumber;
    float value = 0.0f;
    // Out of a float's range (1e400, 1e99) is result_out_of_range; "inf" and "nan" parse.
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (error != std::errc{} || end != number.data() + number.size() || !std::isfinite(value)) throw notANumber;
    return {std::string(text.substr(0, eq)), value};
}

}  // namespace vkphong::scenefile
