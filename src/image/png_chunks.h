// A PNG's chunks walked from its bytes (signature, then length, type, data and CRC of
// each), and zlib streams inflated with a bound: for what needs no pixels, without
// libpng (vkphong info's text, the header's size, --skip-existing's check).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::image {

bool hasPngSignature(std::string_view bytes);

struct PngChunk {
    std::string_view type, data;
};

struct PngChunks {
    std::vector<PngChunk> chunks;  // in file order, up to the first bad one
    // IEND reached, every chunk before it with its length and CRC right. Bytes may follow
    // it: libpng and every viewer ignore them, so info and compare do too.
    bool ended = false;
    // Ended, and nothing after IEND: what vkphong writes (--skip-existing's check).
    bool complete = false;
    std::size_t badOffset = 0;  // where the walk stopped, when not ended
};

// The chunks after the signature (`png` must start with one).
PngChunks walkPngChunks(std::string_view png);

uint32_t bigEndian32(std::string_view bytes, std::size_t at);

struct Inflated {
    enum class Status { Ok, OverLimit, Corrupt };
    Status status = Status::Corrupt;
    std::size_t size = 0;  // bytes produced (at most the limit)
};

// Inflates the zlib stream split over `pieces` (IDAT chunks, or one zTXt's data),
// stopping once it would produce more than `limit` bytes. The bytes go to `out` when it
// is given, else nowhere (a check of the size alone). Data after the stream's end is
// Corrupt.
Inflated inflateZlib(std::span<const std::string_view> pieces, std::size_t limit, std::string* out = nullptr);

}  // namespace vkphong::image
