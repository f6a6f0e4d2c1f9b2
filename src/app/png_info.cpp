#include "png_info.h"

#include "capture/errors.h"
#include "terminal_text.h"

#include "image/png_read.h"
#include "image/png_text_read.h"

#include <cstdio>

using namespace vkphong::capture;

namespace vkphong::app {

int runPngInfo(const std::filesystem::path& path) {
    // The header is checked, the pixels never decoded: only the text is wanted.
    const image::PngFile file = image::openPng(path);
    const image::PngTextChunks chunks = image::readPngText(file.bytes);
    if (!chunks.damage.empty()) throw image::PngReadError(path.string() + ": " + chunks.damage);
    const std::string name = escapedForTerminal(path.string());
    for (const std::string& note : chunks.leftOut)
        std::fprintf(stderr, "vkphong: warning: %s: left out: %s\n", name.c_str(), escapedForTerminal(note).c_str());
    int printed = 0;
    for (const image::PngText& text : chunks.text) {
        // Software is every program's key: it counts only when vkphong wrote it.
        const bool ours = text.key.starts_with("vkphong.") ||
                          (text.key == "Software" && text.value.starts_with("vkphong"));
        if (!ours) continue;
        // Escaped, so a value cannot forge a line or drive the terminal.
        std::printf("%s: %s\n", escapedForTerminal(text.key).c_str(), escapedForTerminal(text.value).c_str());
        ++printed;
    }
    if (printed == 0)
        std::printf("%s: no vkphong metadata (a PNG with no Software or vkphong.* text chunks of vkphong's; "
                    "captured with --no-metadata, or not by vkphong)\n",
                    name.c_str());
    return kExitOk;
}

}  // namespace vkphong::app
