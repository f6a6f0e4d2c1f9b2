// The scene file contract (SCENE_FORMAT.md), read strictly. Choices beyond the contract:
//  - Required: format, camera.eye/center/up, root, and in each light type and to_light,
//    in each parameter value, in each geometry mesh and material. Everything else is
//    optional with these defaults: camera fovy 45, near 0.1, far 100; background and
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
#include "loader.h"

#include "json_parse.h"
#include "json_path.h"

#include "io/input_file.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace vkphong::scene {
namespace {

constexpr std::string_view kFormat = "vkphong-scene/1";

std::string describe(const Json& j) {
    switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array of " + std::to_string(j.size());
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "binary data";
    }
}

// The shortest text that reads back as x: 0.1f prints as "0.1".
std::string shortest(float x) {
    std::array<char, 32> text{};
    const auto end = std::to_chars(text.data(), text.data() + text.size(), x).ptr;
    return std::string(text.data(), end);
}

template <typename Names>
std::string joined(const Names& names) {
    std::string out;
    for (const auto& name : names) out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
}

// One element of the document with the file name and its JSON path, for messages of the
// form "FILE: PATH: what is wrong". Getters check the type and fail with the path.
class Reader {
public:
    Reader(const Json& json, const std::string& file, JsonPath path)
        : json_(&json), file_(&file), path_(std::move(path)) {}

    const Json& json() const { return *json_; }
    const JsonPath& path() const { return path_; }

    [[noreturn]] void fail(const std::string& what) const {
        throw SceneError(*file_ + ": " + (path_.empty() ? "" : path_.text() + ": ") + what);
    }
    [[noreturn]] void expected(const std::string& what) const {
        fail("expected " + what + ", got " + describe(json()));
    }

    // Checks that this is an object with no keys but `known` ones and comments.
    void fields(std::initializer_list<std::string_view> known) const {
        if (!json().is_object()) expected("an object");
        for (auto it = json().begin(); it != json().end(); ++it) {
            if (isComment(it.key()) || std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
            member(it.key(), it.value()).fail("unknown field (known: " + joined(known) + ")");
        }
    }

    std::optional<Reader> find(std::string_view key) const {
        if (!json().is_object()) expected("an object");
        const auto it = json().find(std::string(key));
        if (it == json().end()) return std::nullopt;
        return member(std::string(key), *it);
    }

    Reader at(std::string_view key) const {
        if (auto r = find(key)) return *r;
        fail("missing field " + inQuotes(key));
    }

    // The members of an object that are not comments, in file order.
    std::vector<std::pair<std::string, Reader>> members() const {
        if (!json().is_object()) expected("an object");
        std::vector<std::pair<std::string, Reader>> out;
        for (auto it = json().begin(); it != json().end(); ++it) {
            if (!isComment(it.key())) out.emplace_back(it.key(), member(it.key(), it.value()));
        }
        return out;
    }

    std::vector<Reader> items() const {
        if (!json().is_array()) expected("an array");
        return elements();
    }

    // An array of exactly `count` elements, described as `what` ("numbers", "values").
    std::vector<Reader> items(std::size_t count, const std::string& what) const {
        if (!json().is_array() || json().size() != count) expected(std::to_string(count) + " " + what);
        return elements();
    }

    std::string string() const {
        if (!json().is_string()) expected("a string");
        return json().get<std::string>();
    }

    float number() const {
        if (!json().is_number()) expected("a number");
        const double d = json().get<double>();
        if (!std::isfinite(d)) fail("expected a finite number");
        if (std::abs(d) > std::numeric_limits<float>::max()) {
            fail("number " + json().dump() + " is too large for a float");
        }
        return static_cast<float>(d);
    }

    glm::vec3 vec3() const {
        const std::vector<Reader> v = items(3, "numbers");
        return {v[0].number(), v[1].number(), v[2].number()};
    }

    glm::vec3 colour() const {
        for (const Reader& c : items(3, "numbers")) {
            const float x = c.number();
            if (x < 0.0f || x > 1.0f) c.fail("colour component must be in [0, 1], got " + c.json().dump());
        }
        return vec3();
    }

private:
    Reader member(const std::string& key, const Json& value) const {
        return Reader(value, *file_, path_.key(key));
    }

    std::vector<Reader> elements() const {
        std::vector<Reader> out;
        for (std::size_t i = 0; i < json().size(); ++i) {
            out.emplace_back(json()[i], *file_, path_.index(i));
        }
        return out;
    }

    const Json* json_;
    const std::string* file_;
    JsonPath path_;
};

// Builds the Scene from the document; resolves names (parameters, materials, meshes)
// to indices as it goes, so parameters and materials are read before the tree.
class SceneReader {
public:
    SceneReader(const std::filesystem::path& origin, const Limits& limits)
        : file_(origin.string()), folder_(origin.parent_path()), limits_(limits) {
        scene_.file = origin;
    }

    Scene read(const Json& document) {
        const Reader top(document, file_, {});
        top.fields({"format", "camera", "background", "lighting", "parameters", "materials", "root"});
        readFormat(top.at("format"));
        readCamera(top.at("camera"));
        if (auto r = top.find("background")) scene_.background = r->colour();
        if (auto r = top.find("lighting")) readLighting(*r);
        if (auto r = top.find("parameters")) readParameters(*r);
        if (auto r = top.find("materials")) readMaterials(*r);
        scene_.root = readNode(top.at("root"), 1);
        return std::move(scene_);
    }

private:
    static void readFormat(const Reader& r) {
        const std::string format = r.string();
        if (format != kFormat) {
            r.fail("unsupported format " + inQuotes(format) + " (expected " + inQuotes(kFormat) + ")");
        }
    }

    void readCamera(const Reader& r) {
        r.fields({"eye", "center", "up", "fovy", "near", "far"});
        Camera& c = scene_.camera;
        c.eye = r.at("eye").vec3();
        c.center = r.at("center").vec3();
        c.up = r.at("up").vec3();
        if (auto f = r.find("fovy")) c.fovy = f->number();
        if (auto f = r.find("near")) c.near = f->number();
        if (auto f = r.find("far")) c.far = f->number();

        if (!(c.fovy > 0.0f && c.fovy < 180.0f)) r.at("fovy").fail("fovy must be in (0, 180) degrees");
        if (!(c.near > 0.0f)) r.at("near").fail("near must be greater than 0");
        if (!(c.far > c.near)) {
            r.find("far").value_or(r).fail("far (" + shortest(c.far) + ") must be greater than near (" +
                                           shortest(c.near) + ")");
        }
        if (c.center == c.eye) r.at("center").fail("center must differ from eye");
        const float sine = glm::length(glm::cross(glm::normalize(c.center - c.eye), c.up));
        if (!(sine > 1e-6f * glm::length(c.up))) {
            r.at("up").fail("up must be non-zero and not parallel to the view direction");
        }
    }

    void readLighting(const Reader& r) {
        r.fields({"ambient", "lights"});
        if (auto a = r.find("ambient")) scene_.ambient = a->colour();
        if (auto lights = r.find("lights")) {
            for (const Reader& light : lights->items()) scene_.lights.push_back(readLight(light));
            if (scene_.lights.size() > kMaxLights)
                lights->fail("at most " + std::to_string(kMaxLights) + " lights are supported, got " +
                             std::to_string(scene_.lights.size()));
        }
    }

    static Light readLight(const Reader& r) {
        r.fields({"type", "to_light", "intensity"});
        const Reader type = r.at("type");
        if (type.string() != "directional") {
            type.fail("unknown light type " + inQuotes(type.string()) + " (supported: directional)");
        }
        Light light;
        const Reader toLight = r.at("to_light");
        const glm::vec3 d = toLight.vec3();
        const float largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
        if (largest == 0.0f) toLight.fail("direction must not be zero");
        light.toLight = glm::normalize(d / largest);  // divided first: no overflow in the length
        if (auto i = r.find("intensity")) light.intensity = i->colour();
        return light;
    }

    void readParameters(const Reader& r) {
        for (const auto& [name, p] : r.members()) {
            if (name.empty() || name.front() == '-' || name.find('=') != std::string::npos) {
                p.fail("a parameter name must not be empty, start with \"-\" or contain \"=\"");
            }
            p.fields({"value", "min", "max"});
            Parameter param{name, p.at("value").number(), std::nullopt, std::nullopt};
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
            m.fields({"ke", "ka", "kd", "ks", "shininess"});
            Material material;
            material.name = name;
            if (auto c = m.find("ke")) material.ke = c->colour();
            if (auto c = m.find("ka")) material.ka = c->colour();
            if (auto c = m.find("kd")) material.kd = c->colour();
            if (auto c = m.find("ks")) material.ks = c->colour();
            if (auto n = m.find("shininess")) {
                material.shininess = n->number();
                if (material.shininess < 0.0f) n->fail("shininess must not be negative");
            }
            scene_.materials.push_back(std::move(material));
        }
    }

    Node readNode(const Reader& r, int depth) {
        if (depth > kMaxNodeDepth) r.fail("nodes nested deeper than " + std::to_string(kMaxNodeDepth));
        if (++nodes_ > limits_.nodes) r.fail("at most " + std::to_string(limits_.nodes) + " nodes are supported");
        r.fields({"name", "transform", "geometry", "children"});
        Node node;
        node.path = r.path();
        if (auto n = r.find("name")) node.name = n->string();
        if (auto t = r.find("transform")) node.transform = readTransform(*t);
        if (auto g = r.find("geometry")) {
            for (const Reader& item : g->items()) node.geometry.push_back(readGeometry(item));
        }
        if (auto c = r.find("children")) {
            for (const Reader& child : c->items()) node.children.push_back(readNode(child, depth + 1));
        }
        return node;
    }

    Geometry readGeometry(const Reader& r) {
        if (++geometry_ > limits_.geometry) {
            r.fail("at most " + std::to_string(limits_.geometry) + " geometry items are supported");
        }
        r.fields({"mesh", "material", "transform"});
        Geometry g;
        g.mesh = readMesh(r.at("mesh"));
        g.material = readMaterialName(r.at("material"));
        if (auto t = r.find("transform")) g.transform = readTransform(*t);
        return g;
    }

    std::uint32_t readMesh(const Reader& r) {
        if (r.json().is_string()) {
            const std::string name = r.string();
            return meshIndex(r, "builtin:" + name, name, [&] {
                if (auto mesh = builtinMesh(name)) return *std::move(mesh);
                r.fail("unknown mesh " + inQuotes(name) +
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
                Mesh mesh = loadObj(folder_ / path, limits_.meshTriangles);
                scene_.inputFiles.push_back(folder_ / path);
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

    void countTriangles(const Reader& r, const Mesh& mesh) {
        triangles_ += mesh.indices.size() / 3;
        if (triangles_ > limits_.sceneTriangles) {
            r.fail("at most " + std::to_string(limits_.sceneTriangles) +
                   " triangles in all meshes are supported, got " + std::to_string(triangles_) + " with this one");
        }
    }

    std::uint32_t readMaterialName(const Reader& r) const {
        const std::string name = r.string();
        for (std::size_t i = 0; i < scene_.materials.size(); ++i) {
            if (scene_.materials[i].name == name) return static_cast<std::uint32_t>(i);
        }
        r.fail("unknown material " + inQuotes(name));
    }

    Transform readTransform(const Reader& r) const {
        Transform t;
        for (const Reader& op : r.items()) t.push_back(readOp(op));
        return t;
    }

    TransformOp readOp(const Reader& r) const {
        if (!r.json().is_object()) r.expected("an object like {\"translate\": [x, y, z]}");
        std::vector<std::string> keys;
        for (const auto& [key, value] : r.members()) keys.push_back(key);
        if (keys.size() != 1) {
            r.fail("expected exactly one of translate, rotate, scale, matrix; got " +
                   (keys.empty() ? std::string("none") : joined(keys)));
        }
        const std::string& kind = keys.front();
        const Reader arg = r.at(kind);
        TransformOp op;
        if (kind == "translate" || kind == "scale") {
            op.kind = kind == "translate" ? TransformOp::Kind::Translate : TransformOp::Kind::Scale;
            op.vector = readValues3(arg);
        } else if (kind == "rotate") {
            readRotate(arg, op);
        } else if (kind == "matrix") {
            op.kind = TransformOp::Kind::Matrix;
            const std::vector<Reader> v = arg.items(16, "values (a column-major 4x4 matrix)");
            for (std::size_t i = 0; i < 16; ++i) op.matrix[i] = readValue(v[i]);
        } else {
            arg.fail("unknown transform (expected translate, rotate, scale or matrix)");
        }
        return op;
    }

    void readRotate(const Reader& r, TransformOp& op) const {
        r.fields({"angle", "axis"});
        op.kind = TransformOp::Kind::Rotate;
        op.angle = readValue(r.at("angle"));
        const Reader axis = r.at("axis");
        op.vector = readValues3(axis);
        const bool literalZero = std::all_of(op.vector.begin(), op.vector.end(),
                                             [](const Value& v) { return !v.parameter && v.number == 0.0f; });
        if (literalZero) axis.fail("axis must not be zero");
    }

    std::array<Value, 3> readValues3(const Reader& r) const {
        const std::vector<Reader> v = r.items(3, "values");
        return {readValue(v[0]), readValue(v[1]), readValue(v[2])};
    }

    // A number, or a parameter name optionally prefixed with "-".
    Value readValue(const Reader& r) const {
        if (r.json().is_number()) return Value{r.number(), std::nullopt, false};
        if (!r.json().is_string()) r.expected("a number or a parameter name");
        const std::string text = r.string();
        const bool negate = text.starts_with('-');
        const std::string name = negate ? text.substr(1) : text;
        for (std::size_t i = 0; i < scene_.parameters.size(); ++i) {
            if (scene_.parameters[i].name == name) return Value{0.0f, static_cast<std::uint32_t>(i), negate};
        }
        std::vector<std::string> names;
        for (const Parameter& p : scene_.parameters) names.push_back(p.name);
        r.fail("unknown parameter " + inQuotes(name) + " (parameters: " + (names.empty() ? "none" : joined(names)) +
               ")");
    }

    std::string file_;
    std::filesystem::path folder_;
    Limits limits_;
    Scene scene_;
    std::map<std::string, std::uint32_t> meshes_;  // "builtin:box" / "obj:path" -> index
    std::size_t nodes_ = 0, geometry_ = 0, triangles_ = 0;  // read so far, against limits_
};

// The scene file's text; a file that is not regular or too large is refused unread.
std::string readSceneFile(const std::filesystem::path& file) {
    try {
        return io::readInputFile(file);
    } catch (const io::InputFileError& e) {
        throw SceneError(e.what());
    }
}

}  // namespace

Scene loadScene(const std::filesystem::path& file, const Limits& limits) {
    Scene scene = parseScene(readSceneFile(file), file, limits);
    scene.inputFiles.insert(scene.inputFiles.begin(), file);
    return scene;
}

Scene parseScene(std::string_view json, const std::filesystem::path& origin, const Limits& limits) {
    const Json document = parseJson(json, origin.string());
    return SceneReader(origin, limits).read(document);
}

std::optional<std::string> setParameter(Scene& scene, std::string_view name, float value) {
    const std::string prefix = "--set " + std::string(name) + ": ";
    for (Parameter& p : scene.parameters) {
        if (p.name != name) continue;
        if (!std::isfinite(value)) throw SceneError(prefix + "value must be a finite number");
        if (p.min && value < *p.min) {
            p.value = *p.min;
            return "clamped to min " + shortest(*p.min);
        }
        if (p.max && value > *p.max) {
            p.value = *p.max;
            return "clamped to max " + shortest(*p.max);
        }
        p.value = value;
        return std::nullopt;
    }
    std::vector<std::string> names;
    for (const Parameter& p : scene.parameters) names.push_back(p.name);
    throw SceneError(prefix + "unknown parameter (parameters: " + (names.empty() ? "none" : joined(names)) + ")");
}

std::pair<std::string, float> parseAssignment(std::string_view text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos || eq == 0) {
        throw SceneError("--set \"" + std::string(text) + "\": expected NAME=VALUE");
    }
    const SceneError notANumber("--set " + std::string(text) + ": the value must be a finite number");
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

}  // namespace vkphong::scene
