// A PNG's chunks, walked by hand from the file's bytes (signature, then length, type,
// data, CRC), so tests see what is in the file without trusting the program's reader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vkphong::test {

struct PngChunk {
    std::string type, data;
};

// Empty when `bytes` is not a PNG or a chunk runs past the end.
inline std::vector<PngChunk> pngChunks(const std::string& bytes) {
    static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
    if (bytes.compare(0, 8, kSignature) != 0) return {};
    std::vector<PngChunk> chunks;
    for (std::size_t at = 8; at + 12 <= bytes.size();) {
        uint32_t length = 0;
        for (int i = 0; i < 4; ++i) length = length << 8 | uint8_t(bytes[at + i]);
        if (at + 12 + length > bytes.size()) return {};
        chunks.push_back({bytes.substr(at + 4, 4), bytes.substr(at + 8, length)});
        at += 12 + length;
    }
    return chunks;
}

// The tEXt chunks as key -> text, in file order.
inline std::vector<std::pair<std::string, std::string>> textChunks(const std::string& bytes) {
    std::vector<std::pair<std::string, std::string>> text;
    for (const PngChunk& chunk : pngChunks(bytes)) {
        if (chunk.type != "tEXt") continue;
        const std::size_t nul = chunk.data.find('\0');
        text.emplace_back(chunk.data.substr(0, nul), nul == std::string::npos ? "" : chunk.data.substr(nul + 1));
    }
    return text;
}

}  // namespace vkphong::test
