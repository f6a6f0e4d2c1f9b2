#include "gltf/gltf_reader_error.h"

#include "import/json_path.h"

#include <map>
#include <optional>
#include <regex>

namespace vkphong::import {
namespace {

// The collection holding the objects tinygltf names by its type (its parent_node).
const std::map<std::string, std::string> kCollectionOf = {
    {"Asset", "asset"},   {"Buffer", "buffers"}, {"BufferView", "bufferViews"}, {"Accessor", "accessors"},
    {"Skin", "skins"},    {"Camera", "cameras"}, {"Sampler", "samplers"},       {"Texture", "textures"},
    {"Mesh", "meshes"},   {"Node", "nodes"},     {"Material", "materials"},     {"Image", "images"},
};

bool hasType(const Json& j, const std::string& type) {
    if (type == "bool") return j.is_boolean();
    if (type == "integer" || type == "positive integer") return j.is_number_integer();
    if (type == "number") return j.is_number();
    if (type == "string") return j.is_string();
    if (type == "array") return j.is_array();
    return j.is_object();
}

// The first member `key` (depth first, in document order) whose value is not a `type`.
std::optional<JsonPath> wronglyTyped(const Json& j, const JsonPath& at, const std::string& key, const std::string& type) {
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (it.key() == key && !hasType(it.value(), type)) return at.key(key);
            if (auto found = wronglyTyped(it.value(), at.key(it.key()), key, type)) return found;
        }
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (auto found = wronglyTyped(j[i], at.index(i), key, type)) return found;
        }
    }
    return std::nullopt;
}

// The first object of `collection` that lacks `key`.
std::optional<JsonPath> lacking(const Json& document, const std::string& collection, const std::string& key) {
    const auto it = document.find(collection);
    if (it == document.end()) return std::nullopt;
    const JsonPath at = JsonPath().key(collection);
    if (it->is_object()) return it->contains(key) ? std::nullopt : std::optional(at);
    for (std::size_t i = 0; it->is_array() && i < it->size(); ++i) {
        if ((*it)[i].is_object() && !(*it)[i].contains(key)) return at.index(i);
    }
    return std::nullopt;
}

std::string located(const std::string& file, const std::optional<JsonPath>& path, const std::string& what) {
    return file + ": " + (path ? path->text() + ": " : "") + what;
}

}  // namespace

std::string readerError(const std::string& err, const Json& document, const std::string& file) {
    const std::string line = err.substr(0, err.find('\n'));
    std::smatch m;
    if (std::regex_search(line, m, std::regex("'(\\w+)' property is missing(?: in `?(\\w+))?"))) {
        const auto collection = kCollectionOf.find(m[2].str());
        const std::optional<JsonPath> path =
            collection == kCollectionOf.end() ? std::nullopt : lacking(document, collection->second, m[1].str());
        return located(file, path, "missing property \"" + m[1].str() + "\"" + (path || m[2].str().empty() ? "" : " in a " + m[2].str()));
    }
    if (std::regex_search(line, m, std::regex("'(\\w+)' is missing from non binary glTF file buffer"))) {
        return located(file, lacking(document, "buffers", m[1].str()),
                       "missing property \"" + m[1].str() + "\" (only a GLB's buffer 0 may have none)");
    }
    if (std::regex_search(line, m, std::regex("'(\\w+)' (?:property|value) is not an? ((?:positive )?\\w+)"))) {
        const std::string type = m[2].str() == "JSON" ? "object" : m[2].str();
        const bool vowel = type == "integer" || type == "array" || type == "object";
        return located(file, wronglyTyped(document, {}, m[1].str(), type), std::string("expected ") + (vowel ? "an " : "a ") + type);
    }
    if (std::regex_search(line, m, std::regex("image\\[(\\d+)\\]"))) {
        return located(file, JsonPath().key("images").index(std::stoul(m[1].str())), "the image could not be read");
    }
    return file + ": not valid glTF 2.0 (" + line.substr(0, 80) + ")";
}

}  // namespace vkphong::import
