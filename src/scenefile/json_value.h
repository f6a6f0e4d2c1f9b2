// One element of a scene document as the scene readers see it (internal to the scene
// library), from either parse of the file: simdjson's (fast_document.h), which every
// load tries first, or nlohmann's (import::parseJson), which it falls back on when the
// fast one refuses anything, and which alone writes the messages. The readers ask both
// the same questions and get the same answers; the few answers the fast document cannot
// give exactly (see isUnsigned) make the load fall back.
#pragma once

#include "import/json_parse.h"

// simdjson's inline code warns under this project's -Wnull-dereference (GCC 12, the
// tape's unique_ptr); the element is read in the readers' loops, so it stays inline.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <simdjson.h>
#pragma GCC diagnostic pop

#include <cstddef>
#include <string>
#include <string_view>

namespace vkphong::scenefile {

// Thrown by a fast-document element asked what only the nlohmann document answers; the
// load then reads the file again from nlohmann's.
struct FastPathRefused {};

class JsonValue {
public:
    explicit JsonValue(const import::Json& json) : json_(&json) {}
    explicit JsonValue(simdjson::dom::element element) : fast_(element) {}

    bool fast() const { return json_ == nullptr; }

    // For messages, which only the nlohmann document writes (a fast element throws
    // FastPathRefused): the type, "null", "an object", "an array of 3" ...; the JSON text.
    std::string describe() const;
    std::string dump() const;

    bool is_object() const { return kind() == Kind::Object; }
    bool is_array() const { return kind() == Kind::Array; }
    bool is_string() const { return kind() == Kind::String; }
    bool is_boolean() const { return kind() == Kind::Boolean; }
    bool is_number() const { return kind() == Kind::Number; }
    // An integer written without a minus sign, as nlohmann's number_unsigned. simdjson
    // reads "-0" and "0" as the same int64: a fast element holding 0 throws FastPathRefused.
    bool isUnsigned() const;

    std::size_t size() const;  // an array's or object's elements (as nlohmann: 1 for a scalar, 0 for null)
    std::string_view string() const;     // is_string() first
    double number() const;               // is_number() first
    bool boolean() const;                // is_boolean() first
    std::size_t unsignedNumber() const;  // isUnsigned() first

    // The elements of an array, each passed to visit(element), or the members of an
    // object in file order, to visit(key, value); keys live as long as the document.
    template <typename Visit>
    void eachElement(Visit visit) const;
    template <typename Visit>
    void eachMember(Visit visit) const;
    // The member `key` of an object, with the document's own copy of the key; false if
    // it has none.
    bool member(std::string_view key, std::string_view& storedKey, JsonValue& value) const;

private:
    enum class Kind { Null, Object, Array, String, Boolean, Number };
    Kind kind() const;

    const import::Json* json_ = nullptr;  // the nlohmann element, or
    simdjson::dom::element fast_;         // the simdjson one
};

inline JsonValue::Kind JsonValue::kind() const {
    if (!fast()) {
        if (json_->is_object()) return Kind::Object;
        if (json_->is_array()) return Kind::Array;
        if (json_->is_string()) return Kind::String;
        if (json_->is_boolean()) return Kind::Boolean;
        if (json_->is_number()) return Kind::Number;
        return Kind::Null;  // or binary, which no JSON text holds
    }
    using T = simdjson::dom::element_type;
    switch (fast_.type()) {
    case T::OBJECT: return Kind::Object;
    case T::ARRAY: return Kind::Array;
    case T::STRING: return Kind::String;
    case T::BOOL: return Kind::Boolean;
    case T::INT64:
    case T::UINT64:
    case T::DOUBLE: return Kind::Number;
    case T::NULL_VALUE: break;
    }
    return Kind::Null;
}

// value_unsafe() of a temporary result is a reference into it: the array or object is
// held first, not iterated in place.
template <typename Visit>
void JsonValue::eachElement(Visit visit) const {
    if (!fast()) {
        for (const import::Json& e : *json_) visit(JsonValue(e));
        return;
    }
    const simdjson::dom::array array = fast_.get_array().value_unsafe();
    for (const simdjson::dom::element e : array) visit(JsonValue(e));
}

template <typename Visit>
void JsonValue::eachMember(Visit visit) const {
    if (!fast()) {
        for (auto it = json_->begin(); it != json_->end(); ++it) visit(std::string_view(it.key()), JsonValue(it.value()));
        return;
    }
    const simdjson::dom::object object = fast_.get_object().value_unsafe();
    for (const simdjson::dom::key_value_pair m : object) visit(m.key, JsonValue(m.value));
}

inline bool JsonValue::member(std::string_view key, std::string_view& storedKey, JsonValue& value) const {
    if (!fast()) {
        const auto it = json_->find(std::string(key));
        if (it == json_->end()) return false;
        storedKey = it.key();
        value = JsonValue(*it);
        return true;
    }
    const simdjson::dom::object object = fast_.get_object().value_unsafe();
    for (const simdjson::dom::key_value_pair m : object) {
        if (m.key != key) continue;
        storedKey = m.key;
        value = JsonValue(m.value);
        return true;
    }
    return false;
}

}  // namespace vkphong::scenefile
