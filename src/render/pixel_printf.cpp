#include "render/pixel_printf.h"

#include <cstring>

namespace vkphong::render {
namespace {

constexpr uint32_t kOpExtInstImport = 11;
constexpr std::string_view kPrintfSet = "NonSemantic.DebugPrintf";

// The literal string of an instruction from word `first` on (nul-terminated, packed
// four bytes a word, little-endian as SPIR-V is in memory here).
std::string_view literalAt(std::span<const uint32_t> words, std::size_t first) {
    const char* begin = reinterpret_cast<const char*>(words.data() + first);
    const std::size_t bytes = (words.size() - first) * sizeof(uint32_t);
    return {begin, strnlen(begin, bytes)};
}

}  // namespace

bool callsDebugPrintf(std::span<const uint32_t> spirv) {
    constexpr std::size_t kHeaderWords = 5;
    for (std::size_t at = kHeaderWords; at < spirv.size();) {
        const uint32_t count = spirv[at] >> 16, opcode = spirv[at] & 0xffffu;
        if (count == 0 || at + count > spirv.size()) return false;  // malformed: nothing to find
        // OpExtInstImport: result id, then the set's name.
        if (opcode == kOpExtInstImport && count > 2 && literalAt(spirv.subspan(at, count), 2) == kPrintfSet)
            return true;
        at += count;
    }
    return false;
}

void renderPixel(Capture& capture, Renderer& renderer, const scene::DrawList& draws,
                 const shader::FrameUniforms& frame, Pixel pixel) {
    renderer.setScissor(VkRect2D{{int32_t(pixel.x), int32_t(pixel.y)}, {1, 1}});
    try {
        capture.render(renderer, draws, frame);
    } catch (...) {
        renderer.setScissor(std::nullopt);
        throw;
    }
    renderer.setScissor(std::nullopt);
}

std::vector<std::string> printfLines(Pixel pixel, std::string_view text) {
    const std::string prefix = "vkphong: printf (" + std::to_string(pixel.x) + "," + std::to_string(pixel.y) + "): ";
    while (!text.empty() && text.back() == '\n') text.remove_suffix(1);
    std::vector<std::string> lines;
    for (std::size_t start = 0;;) {
        const std::size_t end = text.find('\n', start);
        lines.push_back(prefix + std::string(text.substr(start, end - start)));
        if (end == std::string_view::npos) return lines;
        start = end + 1;
    }
}

}  // namespace vkphong::render
