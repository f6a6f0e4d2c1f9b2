// The probe's sum, clamped to 8 bits, is the pixel `vkphong capture` writes, at every
// pixel of a small image (issue 21): a tilted box and a sphere under a directional and a
// point light in the Phong mode, every pixel of a 24 x 24 image probed in one session
// (capture/probe.h) and compared with the PNG capture writes for the same options, exact
// at one sample. The library's path, so no process per pixel.
#include "capture/capture.h"
#include "capture/errors.h"
#include "capture/probe.h"

#include "gpu/instance.h"
#include "image/png_read.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace vkphong::capture {
namespace {

namespace fs = std::filesystem;
constexpr std::uint32_t kSize = 24;

const char* kScene = R"({ "format": "vkphong-scene/1",
  "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 40, "near": 0.1, "far": 100 },
  "background": [0.11, 0.2, 0.42],
  "lighting": { "ambient": [0.25, 0.5, 0.75], "lights": [
      { "type": "directional", "to_light": [0.3, 0.5, 1], "intensity": [0.8, 0.6, 0.4] },
      { "type": "point", "position": [1.5, -1, 2.5], "attenuation": [1, 0.2, 0.05], "intensity": [0.6, 0.9, 1.2] } ] },
  "materials": {
    "box": { "ke": [0.05, 0.1, 0.15], "ka": [0.2, 0.3, 0.4], "kd": [0.5, 0.4, 0.3], "ks": [0.5, 0.6, 0.7], "shininess": 12 },
    "ball": { "ka": [0.1, 0.1, 0.1], "kd": [0.2, 0.6, 0.9], "ks": [0.9, 0.9, 0.9], "shininess": 30 } },
  "root": { "name": "root", "children": [
    { "name": "box", "transform": [ { "translate": [-0.75, 0, 0] }, { "rotate": { "angle": 40, "axis": [1, 1, 0.3] } },
                                              { "scale": [1.1, 1.1, 1.1] } ],
      "geometry": [ { "mesh": "box", "material": "box" } ] },
    { "name": "ball", "transform": [ { "translate": [0.8, 0.1, 0.3] }, { "scale": [1.4, 1.4, 1.4] } ],
      "geometry": [ { "mesh": "sphere", "material": "ball" } ] } ] } })";

std::uint8_t toUnorm8(float c) { return std::uint8_t(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

class ProbeEveryPixel : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() / ("vkphong-probe-" + std::to_string(::getpid()));
    void SetUp() override {
        fs::create_directories(dir);
        std::ofstream(dir / "scene.json") << kScene;
    }
    void TearDown() override { fs::remove_all(dir); }

    RenderOptions options(const std::string& interpolation) const {
        RenderOptions o;
        o.scene = dir / "scene.json";
        o.width = o.height = kSize;
        o.shading = "phong";
        o.interpolation = interpolation;
        return o;
    }
    // The PNG `vkphong capture` writes for the options, decoded.
    std::vector<std::uint8_t> captured(const RenderOptions& render) const {
        CaptureOptions capture;
        capture.render = render;
        capture.output = dir / "capture.png";
        capture.noMetadata = true;
        EXPECT_EQ(runCapture(capture), kExitOk);
        return image::readPng(capture.output).rgba;
    }
    void expectEveryPixelFor(const std::string& interpolation) const;
};

// Every pixel: a covered one is the clamped sum of its terms, a background one the
// background, and both are the captured bytes.
void expectEveryPixelIsTheClampedSum(ProbeSession& session, const std::vector<std::uint8_t>& png) {
    ASSERT_EQ(session.rgba(), png) << "the session's image is not capture's";
    int covered[2] = {0, 0};  // per draw
    for (std::uint32_t y = 0; y < kSize; ++y)
        for (std::uint32_t x = 0; x < kSize; ++x) {
            const ProbeReport r = session.probe(x, y);
            const std::size_t at = (std::size_t(y) * kSize + x) * 4;
            for (int c = 0; c < 4; ++c) ASSERT_EQ(r.rgba8[c], png[at + c]) << "pixel " << x << "," << y;
            if (!r.draw) continue;
            ASSERT_TRUE(r.terms) << "pixel " << x << "," << y;
            ++covered[r.draw->index];
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(toUnorm8(r.terms->sum[c]), png[at + c]) << "pixel " << x << "," << y << " channel " << c;
        }
    EXPECT_GT(covered[0], 40);  // the box
    EXPECT_GT(covered[1], 40);  // the sphere
}

void ProbeEveryPixel::expectEveryPixelFor(const std::string& interpolation) const {
    const std::vector<std::uint8_t> png = captured(options(interpolation));
    gpu::Instance instance({true, {}, {}});
    {
        ProbeSession session(instance, options(interpolation));
        expectEveryPixelIsTheClampedSum(session, png);
    }
    EXPECT_EQ(instance.validationMessages(), 0);
}

TEST_F(ProbeEveryPixel, theClampedSumIsTheCapturedPixelAtEveryPixelPerFragment) { expectEveryPixelFor("phong"); }

// Flat shading takes N from the derivatives of P across the pixel's quad: the probe's
// one-pixel draw still has them.
TEST_F(ProbeEveryPixel, theClampedSumIsTheCapturedPixelAtEveryPixelWithFlatFaces) { expectEveryPixelFor("flat"); }

}  // namespace
}  // namespace vkphong::capture
