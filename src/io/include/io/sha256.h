// SHA-256 of bytes, as lowercase hex: the scene's fingerprint in a PNG's metadata
// (vkphong.scene-sha256) and in manifests. Nettle does the hashing (docs/dependencies.md).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace vkphong::io {

// 64 lowercase hex digits, as `sha256sum` prints them.
std::string sha256Hex(std::string_view bytes);

// Of a file's bytes, read as io::readInputFileInPieces reads them (its errors too),
// hashed as they come: the file is never held whole.
std::string sha256HexOfFile(const std::filesystem::path& path);

}  // namespace vkphong::io
