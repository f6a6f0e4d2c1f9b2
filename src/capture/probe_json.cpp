// probe --format json (docs/cli.md, "probe"): the contract's fields (rgba8, draw,
// position, normal, terms) and the extras that say how they were made.
#include "capture/probe.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cstdlib>

namespace vkphong::capture {
namespace {

using json = nlohmann::ordered_json;  // fields in the order the contract lists them

// The float's shortest decimal form as a double, so the JSON says 0.1 and not
// 0.10000000149011612, and reading it back as a float gives the same float.
double shortest(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text - 1, value).ptr;
    *end = '\0';
    return std::strtod(text, nullptr);
}

json vector(glm::vec3 v) { return json::array({shortest(v.x), shortest(v.y), shortest(v.z)}); }

json perLight(const std::vector<glm::vec3>& terms) {
    json list = json::array();
    for (const glm::vec3& t : terms) list.push_back(vector(t));
    return list;
}

json termsJson(const ProbeTerms& t) {
    // Lines and points: the probe records only the sum (ProbeTerms::unlit).
    if (t.unlit) return {{"ke", nullptr}, {"ambient", nullptr}, {"diffuse", nullptr}, {"specular", nullptr},
                         {"sum", vector(t.sum)}};
    return {{"ke", vector(t.ke)},
            {"ambient", vector(t.ambient)},
            {"diffuse", perLight(t.diffuse)},
            {"specular", perLight(t.specular)},
            {"sum", vector(t.sum)}};
}

json drawJson(const ProbeDraw& d) {
    return {{"index", d.index}, {"node", d.names.node}, {"geometry", d.names.geometry}, {"mesh", d.names.mesh},
            {"material", d.names.material}};
}

json lightsJson(const std::vector<ProbeLight>& lights) {
    json list = json::array();
    for (const ProbeLight& l : lights) list.push_back({{"type", l.type}, {"L", vector(l.L)}, {"L_dot_N", shortest(l.LdotN)}});
    return list;
}

json clampedJson(const std::array<bool, 3>& clamped) {
    json list = json::array();
    for (int c = 0; c < 3; ++c)
        if (clamped[c]) list.push_back(std::string(1, "rgb"[c]));
    return list;
}

// Objects to `depth` levels with a key per line, every other value on one line, so a
// triple reads as a triple: {"ke": [0.05,0.1,0.15], ...}.
std::string layout(const json& value, int depth, const std::string& indent = "") {
    if (!value.is_object() || depth == 0 || value.empty()) return value.dump();
    std::string text = "{";
    const char* separator = "\n";
    for (const auto& [key, item] : value.items()) {
        text += separator + indent + "  " + json(key).dump() + ": " + layout(item, depth - 1, indent + "  ");
        separator = ",\n";
    }
    return text + "\n" + indent + "}";
}

}  // namespace

std::string probeJson(const ProbeReport& r) {
    json out = {{"pixel", {r.x, r.y}},
                {"size", {r.width, r.height}},
                {"rgba8", {r.rgba8[0], r.rgba8[1], r.rgba8[2], r.rgba8[3]}},
                {"mode", r.mode},
                {"interpolation", r.interpolation},
                {"term", r.term},
                {"color", r.color},
                {"samples", r.samples}};
    const bool covered = r.draw.has_value();
    out["draw"] = covered ? drawJson(*r.draw) : json(nullptr);
    out["position"] = covered ? vector(r.position) : json(nullptr);
    out["normal"] = r.lit() ? vector(r.normal) : json(nullptr);
    out["depth"] = covered ? json(shortest(r.depth)) : json(nullptr);
    out["lights"] = covered ? lightsJson(r.lights) : json(nullptr);
    out["terms"] = r.terms ? termsJson(*r.terms) : json(nullptr);
    out["clamped"] = clampedJson(r.clamped);
    out["notes"] = r.notes;
    return layout(out, 2) + "\n";
}

}  // namespace vkphong::capture
