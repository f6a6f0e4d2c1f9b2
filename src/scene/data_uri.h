// glTF's embedded buffers and images: a data: URI's base64 payload decoded here in one
// pass (tinygltf's decoder copies the URI twice, looks each character up in a string and
// stops silently at the first bad one, and its message then holds the whole URI).
#pragma once

#include <string>
#include <string_view>

namespace vkphong::scene {

inline bool isDataUri(std::string_view uri) { return uri.starts_with("data:"); }

// The bytes of "data:[MEDIA TYPE];base64,PAYLOAD". Throws std::runtime_error naming what
// is wrong and where, quoting at most the media type (cut to 80 characters): "invalid
// base64 at character 1048577 of the data: URI", "a data: URI without ;base64 ...".
std::string decodeDataUri(std::string_view uri);

}  // namespace vkphong::scene
