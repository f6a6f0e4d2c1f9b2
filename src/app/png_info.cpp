#include "png_info.h"

#include "errors.h"

#include "render/png_read.h"

#include <cstdio>

namespace vkphong::app {

int runPngInfo(const std::filesystem::path& path) {
    const render::DecodedPng png = render::readPng(path);
    int printed = 0;
    for (const render::PngText& text : png.text) {
        // Software is every program's key: it counts only when vkphong wrote it.
        const bool ours = text.key.starts_with("vkphong.") ||
                          (text.key == "Software" && text.value.starts_with("vkphong"));
        if (!ours) continue;
        std::printf("%s: %s\n", text.key.c_str(), text.value.c_str());
        ++printed;
    }
    if (printed == 0)
        std::printf("%s: no vkphong metadata (a PNG with no Software or vkphong.* text chunks of vkphong's; "
                    "captured with --no-metadata, or not by vkphong)\n",
                    path.string().c_str());
    return kExitOk;
}

}  // namespace vkphong::app
