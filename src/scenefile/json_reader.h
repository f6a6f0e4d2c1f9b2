// The scene loader's view of one JSON element (internal to the scene library): the
// element, the file name and its JSON path, with getters that check the type and fail
// with "FILE: PATH: what is wrong".
#pragma once

#include "json_value.h"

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
// form "FILE: PATH: what is wrong". Getters check the type and fail with the path. On
// the fast document (json_value.h) a failure throws FastPathRefused instead: the load
// reads the file again from nlohmann's document, whose Readers write the message.
//
// A Reader made from another (at, find, items, members) refers to it for its path,
// which is made only when asked for: keep the one it came from alive while it is used.
class Reader {
public:
    // The document's root.
    Reader(JsonValue json, const std::string& file) : json_(json), file_(&file) {}

    const JsonValue& json() const { return json_; }
    const std::string& file() const { return *file_; }
    // Made on first use from the parent's, and kept.
    const import::JsonPath& path() const {
        if (!path_) {
            if (!parent_) path_.emplace();
            else path_ = isIndex_ ? parent_->path().index(index_) : parent_->path().key(std::string(key_));
        }
        return *path_;
    }

    [[noreturn]] void fail(const std::string& what) const {
        if (json_.fast()) throw FastPathRefused{};
        throw import::SceneError(*file_ + ": " + (path().empty() ? "" : path().text() + ": ") + what);
    }
    [[noreturn]] void expected(const std::string& what) const {
        if (json_.fast()) throw FastPathRefused{};
        fail("expected " + what + ", got " + json().describe());
    }

    // Checks that this is an object with no keys but `known` ones and comments.
    void fields(std::initializer_list<std::string_view> known) const {
        if (!json().is_object()) expected("an object");
        json().eachMember([&](std::string_view key, JsonValue value) {
            if (import::isComment(key) || std::find(known.begin(), known.end(), key) != known.end()) return;
            Reader(value, *this, key).fail("unknown field (known: " + joined(known) + ")");
        });
    }

    std::optional<Reader> find(std::string_view key) const {
        if (!json().is_object()) expected("an object");
        std::string_view stored;
        JsonValue value = json_;
        if (!json().member(key, stored, value)) return std::nullopt;
        return Reader(value, *this, stored);
    }

    // find() of each of `keys`, in one pass over the object.
    template <std::size_t N>
    std::array<std::optional<Reader>, N> findEach(const std::string_view (&keys)[N]) const {
        if (!json().is_object()) expected("an object");
        std::array<std::optional<Reader>, N> found;
        json().eachMember([&](std::string_view key, JsonValue value) {
            for (std::size_t i = 0; i < N; ++i)
                if (!found[i] && key == keys[i]) found[i] = Reader(value, *this, key);  // the first, as find() takes
        });
        return found;
    }

    Reader at(std::string_view key) const {
        if (auto r = find(key)) return *r;
        fail("missing field " + import::inQuotes(key));
    }

    // The members of an object that are not comments, in file order.
    std::vector<std::pair<std::string, Reader>> members() const {
        if (!json().is_object()) expected("an object");
        std::vector<std::pair<std::string, Reader>> out;
        json().eachMember([&](std::string_view key, JsonValue value) {
            if (!import::isComment(key)) out.emplace_back(std::string(key), Reader(value, *this, key));
        });
        return out;
    }

    // The same, each passed to visit(key, reader) with no vector made.
    template <typename Visit>
    void eachMember(Visit visit) const {
        if (!json().is_object()) expected("an object");
        json().eachMember([&](std::string_view key, JsonValue value) {
            if (!import::isComment(key)) visit(key, Reader(value, *this, key));
        });
    }

    std::vector<Reader> items() const {
        if (!json().is_array()) expected("an array");
        return elements();
    }

    // An array of exactly `count` elements, described as `what` ("numbers", "values").
    std::vector<Reader> items(std::size_t count, std::string_view what) const {
        checkCount(count, what);
        return elements();
    }

    // The same, each passed to visit(reader), or visit(index, reader), with no vector made.
    template <typename Visit>
    void eachItem(Visit visit) const {
        if (!json().is_array()) expected("an array");
        std::size_t i = 0;
        json().eachElement([&](JsonValue value) { visit(Reader(value, *this, i++)); });
    }
    template <typename Visit>
    void eachItem(std::size_t count, std::string_view what, Visit visit) const {
        checkCount(count, what);
        std::size_t i = 0;
        json().eachElement([&](JsonValue value) {
            visit(i, Reader(value, *this, i));
            ++i;
        });
    }

    std::string string() const {
        if (!json().is_string()) expected("a string");
        return std::string(json().string());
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
        const double d = json().number();
        if (!std::isfinite(d)) fail("expected a finite number");
        if (std::abs(d) > std::numeric_limits<float>::max()) {
            fail("number " + json().dump() + " is too large for a float");
        }
        return static_cast<float>(d);
    }

    bool boolean() const {
        if (!json().is_boolean()) expected("true or false");
        return json().boolean();
    }

    glm::vec3 vec3() const {
        glm::vec3 v{};
        eachItem(3, "numbers", [&v](std::size_t i, const Reader& x) { v[glm::length_t(i)] = x.number(); });
        return v;
    }

    glm::vec3 colour() const {
        eachItem(3, "numbers", [](std::size_t, const Reader& c) {
            const float x = c.number();
            if (x < 0.0f || x > 1.0f) c.fail("colour component must be in [0, 1], got " + c.json().dump());
        });
        return vec3();
    }

private:
    Reader(JsonValue json, const Reader& parent, std::string_view key)
        : json_(json), file_(parent.file_), parent_(&parent), key_(key) {}
    Reader(JsonValue json, const Reader& parent, std::size_t index)
        : json_(json), file_(parent.file_), parent_(&parent), index_(index), isIndex_(true) {}

    void checkCount(std::size_t count, std::string_view what) const {
        if (!json().is_array() || json().size() != count) expected(std::to_string(count) + " " + std::string(what));
    }

    std::vector<Reader> elements() const {
        std::vector<Reader> out;
        out.reserve(json().size());
        json().eachElement([&](JsonValue value) { out.push_back(Reader(value, *this, out.size())); });
        return out;
    }

    JsonValue json_;
    const std::string* file_;
    const Reader* parent_ = nullptr;  // the array or object this is in; none for the root
    std::string_view key_;            // in the document: its name as a member
    std::size_t index_ = 0;           // or its index as an element
    bool isIndex_ = false;
    mutable std::optional<import::JsonPath> path_;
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
