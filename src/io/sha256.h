// SHA-256 of bytes, as lowercase hex: the scene's fingerprint in a PNG's metadata
// (vkphong.scene-sha256) and in manifests. Nettle does the hashing (docs/dependencies.md).
#pragma once

#include <string>
#include <string_view>

namespace vkphong::io {

// 64 lowercase hex digits, as `sha256sum` prints them.
std::string sha256Hex(std::string_view bytes);

}  // namespace vkphong::io
