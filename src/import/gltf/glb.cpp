#include "gltf/glb.h"

#include <cstdint>
#include <stdexcept>

namespace vkphong::import {
namespace {

constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON" read little-endian
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

// The little-endian uint32 at `offset`; the caller has checked that it fits.
std::uint32_t word(std::string_view bytes, std::size_t offset) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value |= std::uint32_t(static_cast<unsigned char>(bytes[offset + i])) << (8 * i);
    return value;
}

}  // namespace

bool isGlb(std::string_view bytes) { return bytes.starts_with("glTF"); }

GlbChunks splitGlb(std::string_view bytes, const std::string& file) {
    const auto fail = [&](const std::string& what) { throw std::runtime_error(file + ": " + what); };
    if (bytes.size() < 20) fail("a GLB file of " + std::to_string(bytes.size()) + " bytes is too short");
    const std::uint32_t version = word(bytes, 4);
    if (version == 1) fail("glTF 1.0 is not supported (GLB version 1); vkphong reads glTF 2.0");
    // The header's fields are never printed: they are the file's bytes, whatever it is.
    if (version != 2) fail("unsupported GLB version (vkphong reads version 2)");
    const std::uint32_t length = word(bytes, 8);
    if (length > bytes.size()) fail("the GLB header's length is more than the file's " + std::to_string(bytes.size()) + " bytes");
    const std::string_view body = bytes.substr(0, length);
    GlbChunks chunks;
    for (std::size_t at = 12, index = 0; at < body.size(); ++index) {
        if (body.size() - at < 8) fail("GLB chunk " + std::to_string(index) + " has no room for its header");
        const std::uint32_t chunkLength = word(body, at), type = word(body, at + 4);
        if (chunkLength > body.size() - at - 8) {
            fail("GLB chunk " + std::to_string(index) + " runs past the end of the file's " + std::to_string(body.size()) +
                 " bytes");
        }
        const std::string_view data = body.substr(at + 8, chunkLength);
        if (index == 0 && type != kJsonChunk) fail("the first GLB chunk is not JSON");
        if (index == 0) chunks.json = data;
        if (index == 1 && type != kBinChunk) fail("the second GLB chunk is not a BIN chunk");  // tinygltf wants one
        if (index == 1) chunks.bin = data;
        at += 8 + std::size_t(chunkLength);
    }
    if (chunks.json.data() == nullptr) fail("the GLB file has no JSON chunk");
    return chunks;
}

}  // namespace vkphong::import
