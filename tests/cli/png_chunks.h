// A PNG's chunks, walked by hand from the file's bytes (signature, then length, type,
// data, CRC), so tests see what is in the file without trusting the program's reader;
// and chunks written by hand (CRC, zlib stream), to make the files a reader must survive.
#pragma once

#include <algorithm>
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

inline std::string bigEndian(uint32_t value) {
    return {char(value >> 24), char(value >> 16 & 0xff), char(value >> 8 & 0xff), char(value & 0xff)};
}

// The PNG (and zlib) CRC-32, bit by bit: slow, short and independent of zlib.
inline uint32_t crc32Of(const std::string& bytes) {
    uint32_t crc = 0xffffffffu;
    for (const char c : bytes) {
        crc ^= uint8_t(c);
        for (int k = 0; k < 8; ++k) crc = crc & 1 ? 0xedb88320u ^ (crc >> 1) : crc >> 1;
    }
    return ~crc;
}

// One chunk as the file holds it: length, type, data, CRC.
inline std::string chunkBytes(const std::string& type, const std::string& data) {
    return bigEndian(uint32_t(data.size())) + type + data + bigEndian(crc32Of(type + data));
}

// A PNG of `chunks`, each with its CRC computed anew.
inline std::string pngOf(const std::vector<PngChunk>& chunks) {
    std::string png("\x89PNG\r\n\x1a\n", 8);
    for (const PngChunk& chunk : chunks) png += chunkBytes(chunk.type, chunk.data);
    return png;
}

// `png` with `extra` (whole chunks, chunkBytes) inserted before its first IDAT.
inline std::string withChunksBeforeImageData(const std::string& png, const std::string& extra) {
    std::vector<PngChunk> chunks = pngChunks(png);
    std::string out("\x89PNG\r\n\x1a\n", 8);
    bool inserted = false;
    for (const PngChunk& chunk : chunks) {
        if (chunk.type == "IDAT" && !inserted) out += extra, inserted = true;
        out += chunkBytes(chunk.type, chunk.data);
    }
    return out;
}

// `bytes` as a zlib stream of stored (uncompressed) deflate blocks: what zTXt and
// compressed iTXt hold, made without a compressor.
inline std::string zlibStored(const std::string& bytes) {
    std::string out("\x78\x01", 2);
    std::size_t at = 0;
    do {
        const std::size_t n = std::min<std::size_t>(bytes.size() - at, 65535);
        const bool last = at + n == bytes.size();
        out += char(last ? 1 : 0);
        out += char(n & 0xff), out += char(n >> 8), out += char(~n & 0xff), out += char((~n >> 8) & 0xff);
        out += bytes.substr(at, n);
        at += n;
    } while (at < bytes.size());
    uint32_t a = 1, b = 0;  // Adler-32
    for (const char c : bytes) a = (a + uint8_t(c)) % 65521, b = (b + a) % 65521;
    return out + bigEndian(b << 16 | a);
}

}  // namespace vkphong::test
