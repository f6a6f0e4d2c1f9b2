#include "json_value.h"

namespace vkphong::scenefile {

std::string JsonValue::describe() const {
    if (fast()) throw FastPathRefused{};
    switch (json_->type()) {
    case import::Json::value_t::null: return "null";
    case import::Json::value_t::object: return "an object";
    case import::Json::value_t::array: return "an array of " + std::to_string(json_->size());
    case import::Json::value_t::string: return "a string";
    case import::Json::value_t::boolean: return "a boolean";
    case import::Json::value_t::number_integer:
    case import::Json::value_t::number_unsigned:
    case import::Json::value_t::number_float: return "a number";
    default: return "binary data";
    }
}

std::string JsonValue::dump() const {
    if (fast()) throw FastPathRefused{};
    return json_->dump();
}

bool JsonValue::isUnsigned() const {
    if (!fast()) return json_->is_number_unsigned();
    if (fast_.type() == simdjson::dom::element_type::UINT64) return true;  // beyond int64
    if (fast_.type() != simdjson::dom::element_type::INT64) return false;
    const std::int64_t i = fast_.get_int64().value_unsafe();
    if (i == 0) throw FastPathRefused{};  // "0" is unsigned to nlohmann, "-0" is not
    return i > 0;
}

std::size_t JsonValue::size() const {
    if (!fast()) return json_->size();
    if (fast_.is_array()) return fast_.get_array().value_unsafe().size();
    if (fast_.is_object()) return fast_.get_object().value_unsafe().size();
    return fast_.is_null() ? 0 : 1;
}

std::string_view JsonValue::string() const {
    if (!fast()) return json_->get_ref<const std::string&>();
    return fast_.get_string().value_unsafe();
}

double JsonValue::number() const {
    if (!fast()) return json_->get<double>();
    switch (fast_.type()) {  // integers as nlohmann converts them: a plain cast
    case simdjson::dom::element_type::INT64: return static_cast<double>(fast_.get_int64().value_unsafe());
    case simdjson::dom::element_type::UINT64: return static_cast<double>(fast_.get_uint64().value_unsafe());
    default: return fast_.get_double().value_unsafe();
    }
}

bool JsonValue::boolean() const {
    if (!fast()) return json_->get<bool>();
    return fast_.get_bool().value_unsafe();
}

std::size_t JsonValue::unsignedNumber() const {
    if (!fast()) return json_->get<std::size_t>();
    return fast_.get_uint64().value_unsafe();  // an INT64 above 0 reads as uint64 too
}

}  // namespace vkphong::scenefile
