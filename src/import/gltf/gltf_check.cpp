// What is checked follows the glTF 2.0 specification's schema for the properties vkphong
// reads (asset, scenes, nodes, meshes, accessors, buffer views, buffers, images,
// materials and their textureInfos with KHR_texture_transform, cameras, KHR_lights_punctual
// lights) and what tinygltf requires of the rest (animations, skins), so that no tinygltf
// message reaches the user; extras pass unchecked, as extensions it does not know do
// unless the file requires them.
#include "gltf/gltf_check.h"

#include "import/json_path.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <stdexcept>

namespace vkphong::import {
namespace {

// One element of the document and its path.
struct At {
    const Json* json;
    JsonPath path;

    const Json& operator*() const { return *json; }
    const Json* operator->() const { return json; }
};

// The shortest text that reads back as x: 1 prints as "1", not "1.0".
std::string text(double x) {
    std::array<char, 32> out{};
    return std::string(out.data(), std::to_chars(out.data(), out.data() + out.size(), x).ptr);
}

// A value for a message: a string cut as inQuotes cuts it (it may be megabytes long).
std::string shown(const Json& j) { return j.is_string() ? inQuotes(j.get_ref<const std::string&>()) : j.dump(); }

std::string typeOf(const Json& j) {
    if (j.is_object()) return "an object";
    if (j.is_array()) return "an array";
    if (j.is_string()) return "a string";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number()) return "a number";
    return "null";
}

class GltfCheck {
public:
    GltfCheck(const Json& document, const std::string& file) : top_{&document, {}}, file_(file) {}

    void run() {
        expectObject(top_);
        checkAsset();
        checkExtensions();
        checkLights();
        each("scenes", [&](const At& s) { indices(s, "nodes", "nodes"); });
        index(top_, "scene", "scenes");
        each("nodes", [&](const At& n) { checkNode(n); });
        each("meshes", [&](const At& m) { checkMesh(m); });
        each("accessors", [&](const At& a) { checkAccessor(a); });
        each("bufferViews", [&](const At& v) { checkBufferView(v); });
        each("buffers", [&](const At& b) {
            string(b, "uri");
            count(b, "byteLength", 1, true);
        });
        each("images", [&](const At& i) { checkImage(i); });
        each("textures", [&](const At& t) {
            index(t, "source", "images");
            index(t, "sampler", "samplers");
        });
        each("samplers", [&](const At& s) {
            for (const char* key : {"magFilter", "minFilter", "wrapS", "wrapT"}) count(s, key, 0, false);
        });
        each("materials", [&](const At& m) { checkMaterial(m); });
        each("cameras", [&](const At& c) { checkCamera(c); });
        each("skins", [&](const At& s) {
            indices(s, "joints", "nodes");
            index(s, "inverseBindMatrices", "accessors");
            index(s, "skeleton", "nodes");
        });
        each("animations", [&](const At& a) { checkAnimation(a); });
    }

    std::vector<std::string> warnings() const { return warnings_; }

private:
    [[noreturn]] void fail(const JsonPath& path, const std::string& what) const {
        throw std::runtime_error(file_ + ": " + (path.empty() ? "" : path.text() + ": ") + what);
    }
    [[noreturn]] void expected(const At& at, const std::string& what) const {
        fail(at.path, "expected " + what + ", got " + typeOf(*at));
    }

    void expectObject(const At& at) const {
        if (!at->is_object()) expected(at, "an object");
    }

    std::optional<At> find(const At& object, const char* key, bool required = false) const {
        expectObject(object);
        const auto it = object->find(key);
        if (it == object->end()) {
            if (required) fail(object.path, std::string("missing property \"") + key + "\"");
            return std::nullopt;
        }
        return At{&*it, object.path.key(key)};
    }

    // The items of the top-level array `key`, each passed to `check`.
    template <typename Check>
    void each(const char* key, Check check) const {
        const std::optional<At> array = find(top_, key);
        if (!array) return;
        if (!(*array)->is_array()) expected(*array, "an array");
        for (std::size_t i = 0; i < (*array)->size(); ++i) {
            const At item{&(**array)[i], array->path.index(i)};
            expectObject(item);
            check(item);
        }
    }

    std::size_t sizeOf(const char* array) const {
        const auto it = top_->find(array);
        return it == top_->end() || !it->is_array() ? 0 : it->size();
    }

    void string(const At& o, const char* key, bool required = false) const {
        if (auto at = find(o, key, required); at && !(*at)->is_string()) expected(*at, "a string");
    }

    void boolean(const At& o, const char* key) const {
        if (auto at = find(o, key); at && !(*at)->is_boolean()) expected(*at, "a boolean");
    }

    double numberAt(const At& at, double lo, double hi) const {
        if (!at->is_number()) expected(at, "a number");
        const double x = at->get<double>();
        if (!(x >= lo && x <= hi)) fail(at.path, at->dump() + " is outside [" + text(lo) + ", " + text(hi) + "]");
        return x;
    }

    std::optional<double> number(const At& o, const char* key, double lo, double hi, bool required = false) const {
        if (auto at = find(o, key, required)) return numberAt(*at, lo, hi);
        return std::nullopt;
    }

    // A JSON integer >= `lo` (glTF's counts, offsets and enums; 1.0 is not one).
    std::uint64_t integerAt(const At& at, std::uint64_t lo) const {
        const bool integer = at->is_number_integer();
        if (!integer || (!at->is_number_unsigned() && at->get<std::int64_t>() < 0)) {
            fail(at.path, "expected a non-negative integer, got " + (at->is_number() ? at->dump() : typeOf(*at)));
        }
        const auto value = at->get<std::uint64_t>();
        if (value < lo) fail(at.path, "expected at least " + std::to_string(lo) + ", got " + at->dump());
        return value;
    }

    std::optional<std::uint64_t> count(const At& o, const char* key, std::uint64_t lo, bool required = false) const {
        if (auto at = find(o, key, required)) return integerAt(*at, lo);
        return std::nullopt;
    }

    void indexAt(const At& at, const char* array) const {
        const std::uint64_t i = integerAt(at, 0);
        const std::size_t size = sizeOf(array);
        if (i >= size) {
            fail(at.path, "index " + std::to_string(i) + " out of range (" + std::to_string(size) + " " + array + ")");
        }
    }

    void index(const At& o, const char* key, const char* array, bool required = false) const {
        if (auto at = find(o, key, required)) indexAt(*at, array);
    }

    // An array of indices into `array`.
    void indices(const At& o, const char* key, const char* array) const {
        const std::optional<At> list = find(o, key);
        if (!list) return;
        if (!(*list)->is_array()) expected(*list, "an array of indices");
        for (std::size_t i = 0; i < (*list)->size(); ++i) indexAt({&(**list)[i], list->path.index(i)}, array);
    }

    // An array of `n` numbers in [lo, hi].
    void numbers(const At& o, const char* key, std::size_t n, double lo, double hi) const {
        const std::optional<At> list = find(o, key);
        if (!list) return;
        if (!(*list)->is_array() || (*list)->size() != n) expected(*list, "an array of " + std::to_string(n) + " numbers");
        for (std::size_t i = 0; i < n; ++i) numberAt({&(**list)[i], list->path.index(i)}, lo, hi);
    }

    void oneOf(const At& o, const char* key, std::initializer_list<std::int64_t> allowed, bool required = false) const {
        const std::optional<At> at = find(o, key, required);
        if (!at) return;
        const auto value = static_cast<std::int64_t>(integerAt(*at, 0));
        if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) fail(at->path, "unknown value " + (*at)->dump());
    }

    // glTF 1.0 is named as such (issue 20): its version may be a number, and its
    // top-level collections are objects keyed by id where 2.0 has arrays.
    void checkAsset() const {
        const std::optional<At> asset = find(top_, "asset");
        const auto gltf1 = [&](const std::string& why) {
            fail({}, "glTF 1.0 is not supported (" + why + "); vkphong reads glTF 2.0");
        };
        if (!asset && looksLikeGltf1()) gltf1("its meshes, nodes or accessors are objects by id");
        const At version = *find(*find(top_, "asset", true), "version", true);
        if (version->is_number()) gltf1("asset.version " + version->dump());
        if (!version->is_string()) expected(version, "a string");
        const std::string v = version->get<std::string>();
        if (v.starts_with("1.")) gltf1("asset.version " + inQuotes(v));
        if (!v.starts_with("2.")) fail(version.path, "unsupported glTF version \"" + v + "\" (vkphong reads glTF 2.0)");
    }

    bool looksLikeGltf1() const {
        return std::any_of(std::begin(kCollections), std::end(kCollections), [&](const char* key) {
            const auto it = top_->find(key);
            return it != top_->end() && it->is_object();
        });
    }
    static constexpr const char* kCollections[] = {"meshes", "nodes", "accessors", "bufferViews", "buffers"};

    void checkExtensions() const {
        for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
            const std::optional<At> list = find(top_, key);
            if (!list) continue;
            if (!(*list)->is_array()) expected(*list, "an array of strings");
            for (std::size_t i = 0; i < (*list)->size(); ++i) {
                const At name{&(**list)[i], list->path.index(i)};
                if (!name->is_string()) expected(name, "a string");
                if (std::string(key) == "extensionsRequired") checkSupported(name);
            }
        }
    }

    void checkSupported(const At& name) const {
        const std::string ext = name->get<std::string>();
        const auto& known = kSupportedGltfExtensions;
        if (std::find(std::begin(known), std::end(known), ext) != std::end(known)) return;
        fail(name.path, "the file requires extension " + ext + ", which vkphong does not support" +
                            (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression"
                                 ? " (decompress it first, e.g. with gltfpack or gltf-transform)"
                                 : ""));
    }

    void checkNode(const At& n) const {
        string(n, "name");
        indices(n, "children", "nodes");
        index(n, "mesh", "meshes");
        index(n, "camera", "cameras");
        index(n, "skin", "skins");
        if (const std::optional<At> extensions = find(n, "extensions")) {
            if (auto lamp = find(*extensions, "KHR_lights_punctual")) {
                const At light = *find(*lamp, "light", true);
                const std::uint64_t i = integerAt(light, 0);
                if (i >= lightCount()) {
                    fail(light.path, "index " + std::to_string(i) + " out of range (" + std::to_string(lightCount()) +
                                         " KHR_lights_punctual lights)");
                }
            }
        }
        const double big = 3.4e38;  // finite floats only
        numbers(n, "matrix", 16, -big, big);
        numbers(n, "translation", 3, -big, big);
        numbers(n, "rotation", 4, -big, big);  // normalised when read: rounding may pass 1
        numbers(n, "scale", 3, -big, big);
        if (find(n, "matrix") && (find(n, "translation") || find(n, "rotation") || find(n, "scale"))) {
            fail(n.path, "a node has either \"matrix\" or translation/rotation/scale, not both");
        }
    }

    void checkMesh(const At& m) const {
        string(m, "name");
        const At primitives = *find(m, "primitives", true);
        if (!primitives->is_array() || primitives->empty()) expected(primitives, "a non-empty array");
        for (std::size_t i = 0; i < primitives->size(); ++i) {
            const At p{&(*primitives)[i], primitives.path.index(i)};
            const At attributes = *find(p, "attributes", true);
            expectObject(attributes);
            for (auto it = attributes->begin(); it != attributes->end(); ++it) {
                indexAt({&it.value(), attributes.path.key(it.key())}, "accessors");
            }
            index(p, "indices", "accessors");
            index(p, "material", "materials");
            oneOf(p, "mode", {0, 1, 2, 3, 4, 5, 6});
            if (auto targets = find(p, "targets"); targets && !(*targets)->is_array()) expected(*targets, "an array");
        }
    }

    void checkAccessor(const At& a) const {
        index(a, "bufferView", "bufferViews");
        count(a, "byteOffset", 0);
        oneOf(a, "componentType", {5120, 5121, 5122, 5123, 5125, 5126}, true);
        boolean(a, "normalized");
        count(a, "count", 1, true);
        const At type = *find(a, "type", true);
        const std::initializer_list<const char*> types = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
        if (!type->is_string()) expected(type, "a string");
        if (std::none_of(types.begin(), types.end(), [&](const char* t) { return *type == t; })) {
            fail(type.path, "unknown accessor type " + shown(*type));
        }
        if (const std::optional<At> sparse = find(a, "sparse")) checkSparse(*sparse, *count(a, "count", 1, true));
    }

    // tinygltf keeps the count in an int: 2^31 would wrap, so it is checked here.
    void checkSparse(const At& s, std::uint64_t elements) const {
        if (const std::uint64_t n = *count(s, "count", 1, true); n > elements) {
            fail(s.path.key("count"), std::to_string(n) + " sparse values for " + std::to_string(elements) + " elements");
        }
        const At sparseIndices = *find(s, "indices", true);
        index(sparseIndices, "bufferView", "bufferViews", true);
        count(sparseIndices, "byteOffset", 0);
        oneOf(sparseIndices, "componentType", {5121, 5123, 5125}, true);
        const At values = *find(s, "values", true);
        index(values, "bufferView", "bufferViews", true);
        count(values, "byteOffset", 0);
    }

    void checkBufferView(const At& v) const {
        index(v, "buffer", "buffers", true);
        count(v, "byteOffset", 0);
        count(v, "byteLength", 1, true);
        if (auto stride = count(v, "byteStride", 4); stride && (*stride > 252 || *stride % 4 != 0)) {
            fail(v.path.key("byteStride"), "byteStride must be a multiple of 4 in [4, 252], got " + std::to_string(*stride));
        }
    }

    void checkImage(const At& i) const {
        string(i, "uri");
        index(i, "bufferView", "bufferViews");
        string(i, "mimeType");
        const bool uri = bool(find(i, "uri")), view = bool(find(i, "bufferView"));
        if (uri && view) fail(i.path, "an image has either \"uri\" or \"bufferView\", not both");
        if (!uri && !view) fail(i.path, "missing property \"uri\" (or \"bufferView\")");
    }

    // What tinygltf requires of an animation (its reading is gltf_animation.cpp's).
    void checkAnimation(const At& a) const {
        const At samplers = *find(a, "samplers", true);
        if (!samplers->is_array()) expected(samplers, "an array");
        for (std::size_t i = 0; i < samplers->size(); ++i) {
            const At s{&(*samplers)[i], samplers.path.index(i)};
            index(s, "input", "accessors", true);
            index(s, "output", "accessors", true);
            const std::optional<At> interpolation = find(s, "interpolation");
            if (interpolation && *interpolation->json != "LINEAR" && *interpolation->json != "STEP" &&
                *interpolation->json != "CUBICSPLINE") {
                fail(interpolation->path, "expected \"LINEAR\", \"STEP\" or \"CUBICSPLINE\", got " + shown(**interpolation));
            }
        }
        const At channels = *find(a, "channels", true);
        if (!channels->is_array()) expected(channels, "an array");
        for (std::size_t i = 0; i < channels->size(); ++i) {
            const At c{&(*channels)[i], channels.path.index(i)};
            const std::uint64_t sampler = *count(c, "sampler", 0, true);
            if (sampler >= samplers->size()) {
                fail(c.path.key("sampler"), "index " + std::to_string(sampler) + " out of range (" +
                                                std::to_string(samplers->size()) + " samplers in this animation)");
            }
            const At target = *find(c, "target", true);
            index(target, "node", "nodes", true);
            string(target, "path", true);
        }
    }

    void checkMaterial(const At& m) const {
        string(m, "name");
        if (const std::optional<At> pbr = find(m, "pbrMetallicRoughness")) {
            numbers(*pbr, "baseColorFactor", 4, 0.0, 1.0);
            number(*pbr, "metallicFactor", 0.0, 1.0);
            number(*pbr, "roughnessFactor", 0.0, 1.0);
            textureInfo(*pbr, "baseColorTexture");
            textureInfo(*pbr, "metallicRoughnessTexture");
        }
        for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) textureInfo(m, key);
        if (auto normal = find(m, "normalTexture")) number(*normal, "scale", -3.4e38, 3.4e38);
        if (auto occlusion = find(m, "occlusionTexture")) number(*occlusion, "strength", 0.0, 1.0);
        numbers(m, "emissiveFactor", 3, 0.0, 1.0);
        boolean(m, "doubleSided");
        if (const std::optional<At> mode = find(m, "alphaMode");
            mode && *mode->json != "OPAQUE" && *mode->json != "MASK" && *mode->json != "BLEND") {
            fail(mode->path, "expected \"OPAQUE\", \"MASK\" or \"BLEND\", got " + shown(**mode));
        }
        number(m, "alphaCutoff", 0.0, 3.4e38);
        if (const std::optional<At> extensions = find(m, "extensions")) {
            if (auto strength = find(*extensions, "KHR_materials_emissive_strength")) {
                number(*strength, "emissiveStrength", 0.0, 3.4e38);
            }
        }
    }

    // A texture reference: tinygltf refuses one without "index" in its own words, without a path.
    void textureInfo(const At& o, const char* key) const {
        if (auto texture = find(o, key)) {
            index(*texture, "index", "textures", true);
            count(*texture, "texCoord", 0, false);
            const std::optional<At> extensions = find(*texture, "extensions");
            const auto transform = extensions ? find(*extensions, "KHR_texture_transform") : std::nullopt;
            if (transform && !(*transform)->is_object()) {  // tinygltf drops it: the map is drawn untransformed
                warnings_.push_back(file_ + ": " + transform->path.text() + ": expected an object, got " + typeOf(**transform) +
                                    ": ignored");
            } else if (transform) {
                const double big = 3.4e38;
                numbers(*transform, "offset", 2, -big, big);
                number(*transform, "rotation", -big, big);
                numbers(*transform, "scale", 2, -big, big);
                count(*transform, "texCoord", 0, false);
            }
        }
    }

    // extensions.KHR_lights_punctual.lights: what gltf_lights.h maps (the extension's
    // schema: color in [0, 1], intensity >= 0, range > 0, 0 <= inner < outer <= pi/2).
    void checkLights() const {
        const std::optional<At> lights = punctualLights();
        if (!lights) return;
        if (!(*lights)->is_array()) expected(*lights, "an array");
        for (std::size_t i = 0; i < (*lights)->size(); ++i) {
            const At light{&(**lights)[i], lights->path.index(i)};
            string(light, "name");
            const At type = *find(light, "type", true);
            if (*type != "directional" && *type != "point" && *type != "spot") {
                fail(type.path, "expected \"directional\", \"point\" or \"spot\", got " + shown(*type));
            }
            numbers(light, "color", 3, 0.0, 1.0);
            number(light, "intensity", 0.0, 3.4e38);
            if (auto range = number(light, "range", 0.0, 3.4e38); range && !(*range > 0.0)) {
                fail(light.path.key("range"), "range must be greater than 0");
            }
            if (*type == "spot") checkSpot(*find(light, "spot", true));
        }
    }

    void checkSpot(const At& spot) const {
        const double halfPi = 1.5707963267948966;
        const double inner = number(spot, "innerConeAngle", 0.0, halfPi).value_or(0.0);
        const double outer = number(spot, "outerConeAngle", 0.0, halfPi).value_or(halfPi / 2.0);
        if (!(outer > inner)) {
            fail(spot.path, "outerConeAngle " + text(outer) + " must be greater than innerConeAngle " + text(inner));
        }
    }

    std::optional<At> punctualLights() const {
        const std::optional<At> extensions = find(top_, "extensions");
        if (!extensions) return std::nullopt;
        const std::optional<At> punctual = find(*extensions, "KHR_lights_punctual");
        return punctual ? find(*punctual, "lights") : std::nullopt;
    }

    std::size_t lightCount() const {
        const std::optional<At> lights = punctualLights();
        return lights && (*lights)->is_array() ? (*lights)->size() : 0;
    }

    void checkCamera(const At& c) const {
        const At type = *find(c, "type", true);
        if (*type != "perspective" && *type != "orthographic") {
            fail(type.path, "expected \"perspective\" or \"orthographic\", got " + shown(*type));
        }
        if (*type == "orthographic") {
            checkOrthographic(*find(c, "orthographic", true));
            return;
        }
        const At p = *find(c, "perspective", true);
        const double pi = 3.14159265358979;
        const double yfov = *number(p, "yfov", 0.0, pi, true);
        const double znear = *number(p, "znear", 0.0, 3.4e38, true);
        if (!(yfov > 0.0 && yfov < pi)) fail(p.path.key("yfov"), "yfov must be in (0, pi) radians");
        if (!(znear > 0.0)) fail(p.path.key("znear"), "znear must be greater than 0");
        if (auto zfar = number(p, "zfar", 0.0, 3.4e38); zfar && !(*zfar > znear)) {
            fail(p.path.key("zfar"), "zfar must be greater than znear");
        }
        number(p, "aspectRatio", 0.0, 3.4e38);
    }

    // xmag is not read (the image's aspect sets the width), but must be valid glTF.
    void checkOrthographic(const At& o) const {
        const double ymag = *number(o, "ymag", -3.4e38, 3.4e38, true);
        if (!(ymag > 0.0)) fail(o.path.key("ymag"), "ymag must be greater than 0");
        number(o, "xmag", -3.4e38, 3.4e38, true);
        const double znear = *number(o, "znear", 0.0, 3.4e38, true);
        const double zfar = *number(o, "zfar", 0.0, 3.4e38, true);
        if (!(zfar > znear)) fail(o.path.key("zfar"), "zfar must be greater than znear");
    }

    At top_;
    const std::string& file_;
    mutable std::vector<std::string> warnings_;  // the checks are const: they only look
};

}  // namespace

std::vector<std::string> checkGltfJson(const Json& document, const std::string& file) {
    GltfCheck check(document, file);
    check.run();
    return check.warnings();
}

}  // namespace vkphong::import
