// glTF's embedded buffers and images: a data: URI's base64 payload decoded here in one
// pass (tinygltf's decoder copies the URI twice, looks each character up in a string and
// stops silently at the first bad one, and its message then holds the whole URI).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::import {

inline bool isDataUri(std::string_view uri) { return uri.starts_with("data:"); }

// The bytes of "data:[MEDIA TYPE];base64,PAYLOAD". Throws std::runtime_error naming what
// is wrong and where, quoting at most the media type (cut to 80 characters): "invalid
// base64 at character 1048577 of the data: URI", "a data: URI without ;base64 ...".
std::string decodeDataUri(std::string_view uri);

// glTF JSON text with each long data: URI string (kLiftedUriBytes or more, plain ASCII
// without escapes, so its JSON value is its bytes) cut out and a short placeholder put in
// its place: the JSON parser reads a string a character at a time (10 s for 400 MB),
// and the URI needs no parsing but its decoding. Lines stay where they were.
inline constexpr std::size_t kLiftedUriBytes = 64 * 1024;

struct LiftedDataUris {
    std::string json;                    // the text with placeholders
    std::vector<std::string_view> uris;  // the URIs cut out, into the original text

    // The URI `value` stands for, if it is a placeholder.
    std::optional<std::string_view> find(std::string_view value) const;
};

LiftedDataUris liftDataUris(std::string_view json);

}  // namespace vkphong::import
