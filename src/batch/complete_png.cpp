#include "complete_png.h"

#include "io/input_file.h"

#include <zlib.h>

#include <array>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace vkphong::batch {
namespace {

constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr uint32_t kMaxChunkLength = 0x7fffffff;  // the PNG limit, 2^31 - 1

uint32_t bigEndian32(std::string_view bytes, std::size_t at) {
    uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = value << 8 | uint32_t(static_cast<unsigned char>(bytes[at + i]));
    return value;
}

uint32_t crcOf(std::string_view bytes) {
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size()));
    return uint32_t(crc);
}

struct Chunk {
    std::string_view type, data;
};

// The chunk at `at`, advancing `at` past it, or nullopt when it runs past the end or
// its CRC is wrong.
std::optional<Chunk> chunkAt(std::string_view png, std::size_t& at) {
    if (png.size() - at < 12) return std::nullopt;
    const uint32_t length = bigEndian32(png, at);
    if (length > kMaxChunkLength || png.size() - at - 12 < length) return std::nullopt;
    const std::string_view typeAndData = png.substr(at + 4, 4 + std::size_t(length));
    if (crcOf(typeAndData) != bigEndian32(png, at + 8 + length)) return std::nullopt;
    at += 12 + std::size_t(length);
    return Chunk{typeAndData.substr(0, 4), typeAndData.substr(4)};
}

bool isIhdrOfSize(const Chunk& chunk, uint32_t width, uint32_t height) {
    return chunk.type == "IHDR" && chunk.data.size() == 13 && bigEndian32(chunk.data, 0) == width &&
           bigEndian32(chunk.data, 4) == height;
}

bool isCompletePngData(std::string_view png, uint32_t width, uint32_t height) {
    if (png.size() < kSignature.size() || std::memcmp(png.data(), kSignature.data(), kSignature.size()) != 0)
        return false;
    std::size_t at = kSignature.size();
    for (bool first = true;; first = false) {
        const auto chunk = chunkAt(png, at);
        if (!chunk) return false;
        if (first && !isIhdrOfSize(*chunk, width, height)) return false;
        if (chunk->type == "IEND") return chunk->data.empty() && at == png.size();
    }
}

}  // namespace

bool isCompletePng(const std::filesystem::path& path, uint32_t width, uint32_t height) {
    // readInputFile refuses what is not a regular file before reading (a FIFO would
    // block) and what is over the input limit; either way the frame is rendered again.
    try {
        return isCompletePngData(io::readInputFile(path), width, height);
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace vkphong::batch
