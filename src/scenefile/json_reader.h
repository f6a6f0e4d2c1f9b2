// The scene loader's view of one JSON element (internal to the scene library): the
// element, the file name and its JSON path, with getters that check the type and fail
// with "FILE: PATH: what is wrong".
#pragma once

#include "import/json_parse.h"
#include "import/json_path.h"
#include "scenefile/loader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <glm/glm.hpp>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vkphong::scenefile {

inline std::string describe(const import::Json& j) {
    switch (j.type()) {
    case import::Json::value_t::null: return "null";
    case import::Json::value_t::object: return "an object";
    case import::Json::value_t::array: return "an array of " + std::to_string(j.size());
    case import::Json::value_t::string: return "a string";
    case import::Json::value_t::boolean: return "a boolean";
    case import::Json::value_t::number_integer:
    case import::Json::value_t::number_unsigned:
    case import::Json::value_t::number_float: return "a number";
    default: return "binary data";
    }
}

// The shortest text that reads back as x: 0.1f prints as "0.1".
inline std::string shortest(float x) {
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
    Reader(const import::Json& json, const std::string& file, import::JsonPath path)
        : json_(&json), file_(&file), path_(std::move(path)) {}

    const import::Json& json() const { return *json_; }
    const std::string& file() const { return *file_; }
    const import::JsonPath& path() const { return path_; }

    [[noreturn]] void fail(const std::string& what) const {
        throw import::SceneError(*file_ + ": " + (path_.empty() ? "" : path_.text() + ": ") + what);
    }
    [[noreturn]] void expected(const std::string& what) const {
        fail("expected " + what + ", got " + describe(json()));
    }

    // Checks that this is an object with no keys but `known` ones and comments.
    void fields(std::initializer_list<std::string_view> known) const {
        if (!json().is_object()) expected("an object");
        for (auto it = json().begin(); it != json().end(); ++it) {
            if (import::isComment(it.key()) || std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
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
        fail("missing field " + import::inQuotes(key));
    }

    // The members of an object that are not comments, in file order.
    std::vector<std::pair<std::string, Reader>> members() const {
        if (!json().is_object()) expected("an object");
        std::vector<std::pair<std::string, Reader>> out;
        for (auto it = json().begin(); it != json().end(); ++it) {
            if (!import::isComment(it.key())) out.emplace_back(it.key(), member(it.key(), it.value()));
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

    // The string as one of `choices` (name, value); another one fails with
    // "unknown WHAT "x" (supported: a, b, c)".
    template <typename T>
    T choice(const std::string& what, std::initializer_list<std::pair<std::string_view, T>> choices) const {
        const std::string name = string();
        std::vector<std::string_view> names;
        for (const auto& [word, value] : choices) {
            if (word == name) return value;
            names.push_back(word);
        }
        fail("unknown " + what + " " + import::inQuotes(name) + " (supported: " + joined(names) + ")");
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

    bool boolean() const {
        if (!json().is_boolean()) expected("true or false");
        return json().get<bool>();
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
    Reader member(const std::string& key, const import::Json& value) const {
        return Reader(value, *file_, path_.key(key));
    }

    std::vector<Reader> elements() const {
        std::vector<Reader> out;
        for (std::size_t i = 0; i < json().size(); ++i) {
            out.emplace_back(json()[i], *file_, path_.index(i));
        }
        return out;
    }

    const import::Json* json_;
    const std::string* file_;
    import::JsonPath path_;
};

// A material's fields ke, ka, kd, ks and shininess, each optional, into `m`.
inline void readMaterialFields(const Reader& r, scene::Material& m) {
    r.fields({"ke", "ka", "kd", "ks", "shininess"});
    if (auto c = r.find("ke")) m.ke = c->colour();
    if (auto c = r.find("ka")) m.ka = c->colour();
    if (auto c = r.find("kd")) m.kd = c->colour();
    if (auto c = r.find("ks")) m.ks = c->colour();
    if (auto n = r.find("shininess")) {
        m.shininess = n->number();
        if (m.shininess < 0.0f) n->fail("shininess must not be negative");
    }
}

// The index of the material `r` names among the scene file's own first `count`
// materials (imported ones, which follow them, cannot be named).
inline std::uint32_t sceneMaterialIndex(const scene::Scene& scene, std::size_t count, const Reader& r) {
    const std::string name = r.string();
    for (std::size_t i = 0; i < count; ++i) {
        if (scene.materials[i].name == name) return static_cast<std::uint32_t>(i);
    }
    r.fail("unknown material " + import::inQuotes(name));
}

}  // namespace vkphong::scenefile
