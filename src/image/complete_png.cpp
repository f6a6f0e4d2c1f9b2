#include "image/complete_png.h"

#include "png_chunks.h"

#include "io/input_file.h"

#include <string>
#include <string_view>

namespace vkphong::image {
namespace {

// IHDR of this size and layout, as vkphong writes frames, not interlaced.
bool isIhdrOfFrame(const image::PngChunk& chunk, uint32_t width, uint32_t height, PngLayout layout) {
    const bool rgba8 = layout == PngLayout::Rgba8;
    return chunk.type == "IHDR" && chunk.data.size() == 13 && image::bigEndian32(chunk.data, 0) == width &&
           image::bigEndian32(chunk.data, 4) == height && chunk.data[8] == (rgba8 ? 8 : 16) &&
           chunk.data[9] == (rgba8 ? 6 : 0) && chunk.data[12] == 0;
}

// The image data inflates to exactly its rows: a filter byte and 4 bytes a pixel each
// (pixelBytes: 4 for RGBA8, 2 for grey 16).
// The filters are not undone: a stream that inflates whole is what a killed or
// corrupted write does not leave.
bool imageDataInflates(const std::vector<image::PngChunk>& chunks, uint32_t width, uint32_t height,
                       std::size_t pixelBytes) {
    std::vector<std::string_view> idat;
    for (const image::PngChunk& chunk : chunks)
        if (chunk.type == "IDAT") idat.push_back(chunk.data);
    const std::size_t rows = std::size_t(height) * (1 + std::size_t(width) * pixelBytes);
    const image::Inflated inflated = image::inflateZlib(idat, rows);
    return inflated.status == image::Inflated::Status::Ok && inflated.size == rows;
}

bool isCompletePngData(std::string_view png, uint32_t width, uint32_t height, PngLayout layout) {
    if (!image::hasPngSignature(png)) return false;
    const image::PngChunks walk = image::walkPngChunks(png);
    const std::size_t pixelBytes = layout == PngLayout::Rgba8 ? 4 : 2;
    return walk.complete && isIhdrOfFrame(walk.chunks.front(), width, height, layout) &&
           imageDataInflates(walk.chunks, width, height, pixelBytes);
}

}  // namespace

bool isCompletePng(const std::filesystem::path& path, uint32_t width, uint32_t height, PngLayout layout) {
    // readInputFile refuses what is not a regular file before reading (a FIFO would
    // block) and what is over the input limit; either way the frame is rendered again.
    try {
        return isCompletePngData(io::readInputFile(path), width, height, layout);
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace vkphong::image
