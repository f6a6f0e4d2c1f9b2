// The capture path's promises: identical inputs give identical bytes, the PNG holds
// exactly the pixels read back, and a failed write leaves no file behind.
#include "gpu_environment.h"
#include "scene_text.h"

#include "image/png_file.h"

#include <stb_image.h>

#include <filesystem>
#include <unistd.h>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

class CaptureImage : public TempDirTest {
protected:
    static std::string robotLike() {
        SceneText text;
        text.children = node(R"([ { "rotate": { "angle": 33, "axis": [1, 1, 0] } }, { "scale": [1.5, 1, 1] } ])") +
                        "," + node(R"([ { "translate": [1, 1, 0] } ])", "sphere");
        return text.json();
    }
};

TEST_F(CaptureImage, twoRendersOfTheSameInputAreByteIdentical) {
    const Pixels a = renderJson(robotLike(), {.width = 96, .height = 64, .samples = 4});
    const Pixels b = renderJson(robotLike(), {.width = 96, .height = 64, .samples = 4});
    EXPECT_EQ(a.rgba, b.rgba);
}

TEST_F(CaptureImage, pngHoldsTheReadBackPixelsTopRowFirst) {
    const Pixels p = renderJson(robotLike(), {.width = 96, .height = 64});
    const fs::path file = dir / "out.png";
    image::writePng(file, p.width, p.height, p.rgba);
    int w = 0, h = 0, channels = 0;
    stbi_uc* decoded = stbi_load(file.c_str(), &w, &h, &channels, 4);
    ASSERT_NE(decoded, nullptr);
    EXPECT_EQ(w, 96);
    EXPECT_EQ(h, 64);
    EXPECT_EQ(channels, 4);
    EXPECT_TRUE(std::equal(p.rgba.begin(), p.rgba.end(), decoded));
    stbi_image_free(decoded);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "temporary file left";
}

TEST_F(CaptureImage, failedWriteLeavesNothingBehind) {
    const std::vector<uint8_t> rgba(4 * 4 * 4, 128);
    const fs::path missing = dir / "no-such-folder" / "out.png";
    EXPECT_THROW(image::writePng(missing, 4, 4, rgba), image::WriteError);
    EXPECT_FALSE(fs::exists(missing));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
}

TEST_F(CaptureImage, rewritingAnExistingPngReplacesItWhole) {
    const fs::path file = dir / "out.png";
    image::writePng(file, 2, 2, std::vector<uint8_t>(16, 10));
    image::writePng(file, 2, 2, std::vector<uint8_t>(16, 200));
    int w = 0, h = 0, channels = 0;
    stbi_uc* decoded = stbi_load(file.c_str(), &w, &h, &channels, 4);
    ASSERT_NE(decoded, nullptr);
    EXPECT_EQ(decoded[0], 200);
    stbi_image_free(decoded);
}

}  // namespace
}  // namespace vkphong::test
