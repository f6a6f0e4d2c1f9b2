// Texture sizes are checked from the image's header before anything is decoded: the
// side limit, the decoded-texture budget (VKPHONG_MAX_TEXTURE_BYTES) and its message.
#include "scenefile/model_scene.h"
#include "import/texture.h"

#include "gltf_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace vkphong::import {
namespace {

std::string bigEndian32(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16 & 0xFF), char(v >> 8 & 0xFF), char(v & 0xFF)};
}

// A PNG's signature and IHDR chunk: all a header check reads (no image data follows).
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
    return std::string("\x89PNG\r\n\x1a\n", 8) + bigEndian32(13) + "IHDR" + bigEndian32(width) + bigEndian32(height) +
           std::string("\x08\x06\x00\x00\x00", 5) + bigEndian32(0);
}

// A JPEG's SOI, an APP0 segment, then a baseline SOF0 header.
std::string jpegHeader(std::uint16_t width, std::uint16_t height) {
    const std::string app0 = std::string("\xFF\xE0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00", 18);
    return std::string("\xFF\xD8", 2) + app0 + std::string("\xFF\xC0\x00\x11\x08", 5) + char(height >> 8) +
           char(height & 0xFF) + char(width >> 8) + char(width & 0xFF) + std::string(12, '\x01');
}

std::string errorOf(const std::string& bytes) {
    try {
        (void)decodeTexture(bytes, "wood.png");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

class TextureBudget : public ::testing::Test {
protected:
    void TearDown() override { ::unsetenv("VKPHONG_MAX_TEXTURE_BYTES"); }
};

TEST_F(TextureBudget, aSideOverTheLimitIsNamedFromTheHeaderWhereStbImageSaysUnknownImageType) {
    EXPECT_EQ(errorOf(pngHeader(60000, 16)), "wood.png: 60000 x 16 texels exceed the limit of 16384 on a side");
    EXPECT_EQ(errorOf(jpegHeader(60000, 8)), "wood.png: 60000 x 8 texels exceed the limit of 16384 on a side");
    EXPECT_EQ(errorOf(pngHeader(0, 16)), "wood.png: the image header gives 0 x 16 texels");
}

TEST_F(TextureBudget, anImageOverTheDefaultBudgetIsRefusedBeforeItIsDecoded) {
    EXPECT_EQ(kDefaultTextureBytes, 256u << 20);
    // 1 GiB decoded from a header of 33 bytes: refused without a byte of it decoded.
    EXPECT_EQ(errorOf(pngHeader(16384, 16384)),
              "wood.png: 16384 x 16384 texels (1024.0 MiB decoded) are over the texture budget of 256.0 MiB "
              "(set VKPHONG_MAX_TEXTURE_BYTES to raise it)");
    ::setenv("VKPHONG_MAX_TEXTURE_BYTES", "2147483648", 1);
    EXPECT_EQ(errorOf(pngHeader(16384, 16384)), "wood.png: cannot decode the image");  // now decoded: no data
}

TEST_F(TextureBudget, theBudgetVariableSetsTheLimitInBytesAndAMalformedOneIsRefused) {
    const auto model = test::gltfData("textured_quad.gltf");  // one 2 x 2 texture: 16 bytes
    ::setenv("VKPHONG_MAX_TEXTURE_BYTES", "16", 1);
    EXPECT_EQ(scenefile::sceneForModel(model).textures.size(), 1u);
    ::setenv("VKPHONG_MAX_TEXTURE_BYTES", "15", 1);
    try {
        (void)scenefile::sceneForModel(model);
        ADD_FAILURE() << "a texture over the budget was loaded";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("images[0]: 2 x 2 texels (16 bytes decoded) are over the texture budget of "
                                             "15 bytes (set VKPHONG_MAX_TEXTURE_BYTES to raise it)"),
                  std::string::npos)
            << e.what();
    }
    for (const char* bad : {"0", "-1", "1e9", "12abc", "lots"}) {
        ::setenv("VKPHONG_MAX_TEXTURE_BYTES", bad, 1);
        EXPECT_EQ(errorOf(pngHeader(2, 2)),
                  std::string("VKPHONG_MAX_TEXTURE_BYTES: expected a positive integer (bytes), got ") + bad);
    }
}

}  // namespace
}  // namespace vkphong::import
