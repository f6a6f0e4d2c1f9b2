#include "image/complete_png.h"

#include "png_chunks.h"

#include "io/input_file.h"

#include <string>
#include <string_view>

namespace vkphong::image {
namespace {

// IHDR of this size, as vkphong writes frames: 8-bit RGBA, not interlaced.
bool isIhdrOfFrame(const image::PngChunk& chunk, uint32_t width, uint32_t height) {
    return chunk.type == "IHDR" && chunk.data.size() == 13 && image::bigEndian32(chunk.data, 0) == width &&
           image::bigEndian32(chunk.data, 4) == height && chunk.data[8] == 8 && chunk.data[9] == 6 &&
           chunk.data[12] == 0;
}

// The image data inflates to exactly its rows: a filter byte and 4 bytes a pixel each.
// The filters are not undone: a stream that inflates whole is what a killed or
// corrupted write does not leave.
bool imageDataInflates(const std::vector<image::PngChunk>& chunks, uint32_t width, uint32_t height) {
    std::vector<std::string_view> idat;
    for (const image::PngChunk& chunk : chunks)
        if (chunk.type == "IDAT") idat.push_back(chunk.data);
    const std::size_t rows = std::size_t(height) * (1 + std::size_t(width) * 4);
    const image::Inflated inflated = image::inflateZlib(idat, rows);
    return inflated.status == image::Inflated::Status::Ok && inflated.size == rows;
}

bool isCompletePngData(std::string_view png, uint32_t width, uint32_t height) {
    if (!image::hasPngSignature(png)) return false;
    const image::PngChunks walk = image::walkPngChunks(png);
    return walk.complete && isIhdrOfFrame(walk.chunks.front(), width, height) &&
           imageDataInflates(walk.chunks, width, height);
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

}  // namespace vkphong::image
