// Point and spot lights against OpenGL's fixed-function pipeline (OSMesa): GL_POSITION
// with w = 1, GL_*_ATTENUATION, GL_SPOT_DIRECTION / CUTOFF / EXPONENT. GL lights per
// vertex, so the reference draws a plane cut into 128 x 128 cells (a vertex every 1/16),
// on which per-vertex lighting converges to per-fragment lighting. The plane fills the
// image (no geometry edges), so every pixel is compared:
//   - vkphong --interpolation gouraud on the same mesh, lit per vertex like GL, matches
//     it within kGouraudTolerance everywhere, the cone's edge included;
//   - vkphong's per-fragment image matches it within kPerFragmentTolerance away from the
//     cone's edge: within kEdgeBand degrees of the cutoff GL's per-vertex cone smears
//     over a cell (a cell spans up to ~2 degrees seen from the spot here), while
//     vkphong's edge is sharp.
// Measured (OSMesa and lavapipe, this machine's Mesa): point light, gouraud 0/255 and
// per fragment 1/255 over all 19200 pixels; spot and point, gouraud 1/255 over all
// pixels, per fragment 1/255 over the 15807 pixels more than 3 degrees from the edge
// (with a 1.5 degree band, 4 pixels differ by up to 15/255). The tolerances are those.
#include "gl_reference.h"
#include "gpu_environment.h"
#include "light_reference.h"
#include "scene_text.h"

#include "image/png_file.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace vkphong::test {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 120;
constexpr int kGouraudTolerance = 1, kPerFragmentTolerance = 1;  // per channel, in 1/255
constexpr float kEdgeBand = 3.0f;                                  // degrees either side of the cutoff

struct Difference {
    int max = 0;
    int over = 0;  // pixels differing by more than the tolerance
    int compared = 0;
};

// Over the pixels `counts` keeps, per channel.
template <typename Keep>
Difference compare(const Pixels& a, const Pixels& b, int tolerance, Keep counts) {
    Difference d;
    for (uint32_t y = 0; y < a.height; ++y) {
        for (uint32_t x = 0; x < a.width; ++x) {
            if (!counts(x, y)) continue;
            const glm::ivec3 e = glm::abs(a.at(x, y) - b.at(x, y));
            const int m = std::max({e.r, e.g, e.b});
            d.max = std::max(d.max, m);
            d.over += m > tolerance;
            ++d.compared;
        }
    }
    return d;
}

// An oblique view of an 8 x 8 grid plane that fills the image.
SceneText gridScene(const std::filesystem::path& obj, const std::string& lights) {
    writeGridObj(obj, 8.0f, 128);
    SceneText text;
    text.eye = "[0, 4, 4]";
    text.ambient = "[0.2, 0.2, 0.2]";
    text.materials = R"("m": { "ke": [0.02, 0.03, 0.04], "ka": [0.2, 0.3, 0.4], "kd": [0.7, 0.6, 0.5] })";
    text.lights = lights;
    text.children = R"({ "geometry": [ { "mesh": { "obj": ")" + obj.string() + R"(" }, "material": "m" } ] })";
    return text;
}

class GlPositional : public TempDirTest {
protected:
    // The three images of `text`, and the comparisons the header describes; `keep` picks
    // the pixels where per-fragment and per-vertex lighting are expected to agree.
    template <typename Keep>
    void expectMatchesGl(const scene::Scene& s, Keep keep) {
        using render::Interpolation;
        const Pixels gl{kWidth, kHeight, renderFixedFunctionGl(s, kWidth, kHeight)};
        const Pixels gouraud = renderScene(s, {.width = kWidth, .height = kHeight, .interpolation = Interpolation::Gouraud});
        const Pixels phong = renderScene(s, {.width = kWidth, .height = kHeight});
        const Difference g = compare(gouraud, gl, kGouraudTolerance, [](uint32_t, uint32_t) { return true; });
        const Difference p = compare(phong, gl, kPerFragmentTolerance, keep);
        std::cout << "  gouraud vs GL: max " << g.max << "/255 over " << g.compared << " pixels; per fragment vs GL: max "
                  << p.max << "/255 over " << p.compared << " pixels\n";
        EXPECT_EQ(g.over, 0) << "max difference " << g.max;
        EXPECT_EQ(p.over, 0) << "max difference " << p.max;
        EXPECT_GT(p.compared, int(kWidth * kHeight) / 2);
        // The lit region is not flat: the falloff is there to compare.
        const glm::ivec3 lo = glm::min(gl.at(0, kHeight - 1), gl.at(kWidth / 2, kHeight / 2));
        const glm::ivec3 hi = glm::max(gl.at(0, kHeight - 1), gl.at(kWidth / 2, kHeight / 2));
        EXPECT_GT(hi.r - lo.r, 20) << "the image has no falloff";
        if (HasFailure()) {  // both images in the working directory, to look at
            const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
            image::writePng(name + ".gl.png", kWidth, kHeight, gl.rgba);
            image::writePng(name + ".vkphong.png", kWidth, kHeight, phong.rgba);
        }
    }
};

TEST_F(GlPositional, pointLightWithAttenuationMatchesFixedFunctionGl) {
    const SceneText text = gridScene(dir / "grid.obj", pointLight({0.5f, 1.2f, 0.3f}, {0.6f, 0.3f, 0.4f}, "[1.6, 1.4, 1.2]"));
    expectMatchesGl(parseText(text), [](uint32_t, uint32_t) { return true; });
}

TEST_F(GlPositional, spotLightWithExponentMatchesFixedFunctionGl) {
    // D tilted off the vertical and a point light beside it: L, the cone and two falloffs.
    const std::string lights = R"({ "type": "spot", "position": [-0.5, 2, 0], "direction": [0.3, -1, -0.2],
                                    "cutoff": 35, "exponent": 6, "intensity": [1.5, 1.3, 1.1],
                                    "attenuation": [0.5, 0.2, 0.1] },
                                  { "type": "point", "position": [2, 1, 1], "intensity": [0.3, 0.2, 0.4],
                                    "attenuation": [1, 0, 0.5] })";
    const scene::Scene s = parseText(gridScene(dir / "grid.obj", lights));
    const scene::Light spot = s.lights[0];
    expectMatchesGl(s, [&](uint32_t x, uint32_t y) {
        const glm::vec3 P = seenOnPlane(s, kWidth, kHeight, x, y);
        const float angle = glm::degrees(std::acos(glm::dot(glm::normalize(P - spot.position), spot.direction)));
        return std::abs(angle - spot.cutoff) > kEdgeBand;
    });
}

}  // namespace
}  // namespace vkphong::test
