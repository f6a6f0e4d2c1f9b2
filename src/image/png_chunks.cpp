#include "png_chunks.h"

#include <zlib.h>

#include <array>
#include <cstring>
#include <new>

namespace vkphong::image {
namespace {

constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr uint32_t kMaxChunkLength = 0x7fffffff;  // the PNG limit, 2^31 - 1

uint32_t crcOf(std::string_view bytes) {
    // uInt is 32 bits: type and data of the largest chunk, 2^31 + 3 bytes, fit.
    return uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size())));
}

// The chunk at `at`, advancing `at` past it, or false when it runs past the end or its
// CRC is wrong.
bool chunkAt(std::string_view png, std::size_t& at, PngChunk& chunk) {
    if (png.size() - at < 12) return false;
    const uint32_t length = bigEndian32(png, at);
    if (length > kMaxChunkLength || png.size() - at - 12 < length) return false;
    const std::string_view typeAndData = png.substr(at + 4, 4 + std::size_t(length));
    if (crcOf(typeAndData) != bigEndian32(png, at + 8 + length)) return false;
    at += 12 + std::size_t(length);
    chunk = {typeAndData.substr(0, 4), typeAndData.substr(4)};
    return true;
}

}  // namespace

bool hasPngSignature(std::string_view bytes) {
    return bytes.size() >= kSignature.size() && std::memcmp(bytes.data(), kSignature.data(), kSignature.size()) == 0;
}

uint32_t bigEndian32(std::string_view bytes, std::size_t at) {
    uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = value << 8 | uint32_t(static_cast<unsigned char>(bytes[at + i]));
    return value;
}

PngChunks walkPngChunks(std::string_view png) {
    PngChunks walk;
    std::size_t at = kSignature.size();
    for (PngChunk chunk; chunkAt(png, at, chunk);) {
        walk.chunks.push_back(chunk);
        if (chunk.type == "IEND") {
            walk.ended = chunk.data.empty();
            walk.complete = walk.ended && at == png.size();
            break;
        }
    }
    walk.badOffset = walk.ended ? 0 : at;
    return walk;
}

Inflated inflateZlib(std::span<const std::string_view> pieces, std::size_t limit, std::string* out) {
    z_stream stream{};
    if (inflateInit(&stream) != Z_OK) throw std::bad_alloc();
    std::array<unsigned char, 65536> buffer;
    Inflated result;
    std::size_t next = 0;  // the piece to feed when the input runs out
    for (int status = Z_OK; status == Z_OK;) {
        if (stream.avail_in == 0 && next < pieces.size()) {
            stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(pieces[next].data()));
            stream.avail_in = uInt(pieces[next++].size());  // a chunk is at most 2^31 - 1 bytes
        }
        stream.next_out = buffer.data();
        stream.avail_out = uInt(buffer.size());
        status = inflate(&stream, Z_NO_FLUSH);
        const std::size_t produced = buffer.size() - stream.avail_out;
        if (produced > limit - result.size) {
            result.status = Inflated::Status::OverLimit;
            break;
        }
        if (out) out->append(reinterpret_cast<const char*>(buffer.data()), produced);
        result.size += produced;
        // No progress for want of input: go on with the next piece, if there is one.
        if (status == Z_BUF_ERROR && stream.avail_in == 0 && next < pieces.size()) status = Z_OK;
        if (status == Z_STREAM_END) {
            bool trailing = stream.avail_in > 0;
            for (; next < pieces.size(); ++next) trailing = trailing || !pieces[next].empty();
            result.status = trailing ? Inflated::Status::Corrupt : Inflated::Status::Ok;
        }
    }
    inflateEnd(&stream);
    return result;
}

}  // namespace vkphong::image
