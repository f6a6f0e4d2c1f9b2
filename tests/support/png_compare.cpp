#include "png_compare.h"

#include <stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace vkphong::test {

Image readPng(const std::string& path) {
    Image image;
    int channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
    if (!data) return image;
    image.rgba.assign(data, data + std::size_t(image.width) * image.height * 4);
    stbi_image_free(data);
    return image;
}

Difference compare(const Image& a, const Image& b, int tolerance) {
    if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
    Difference d{0, 0, a.width, a.height, -1, -1};
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int worst = 0;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.channel(x, y, c) - b.channel(x, y, c)));
            d.maxChannel = std::max(d.maxChannel, worst);
            if (worst <= tolerance) continue;
            ++d.pixels;
            d.minX = std::min(d.minX, x);
            d.minY = std::min(d.minY, y);
            d.maxX = std::max(d.maxX, x);
            d.maxY = std::max(d.maxY, y);
        }
    return d;
}

Difference drawnBox(const Image& image) {
    const Image black{image.width, image.height, std::vector<uint8_t>(image.rgba.size(), 0)};
    return compare(image, black, 0);
}

}  // namespace vkphong::test
