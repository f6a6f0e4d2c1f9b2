// Probes of the specular terms and of term isolation. Each centre pixel is checked,
// within 1/255, against the equation on the CPU (phong_reference.h):
//     I = ke + ka La + sum kd Ld max(0, N.L) + sum ks Ld max(0, R.V)^n   (phong)
//                                             + sum ks Ld max(0, N.H)^n   (blinn)
// The images are 65 x 65: with an odd size the centre pixel's centre lies on the view
// axis, so V there is exactly +z and R.V, N.H follow from the angles alone.
#include "gpu_environment.h"
#include "phong_reference.h"
#include "scene_text.h"

#include "scenefile/loader.h"

#include <cmath>
#include <cstdio>

namespace vkphong::test {
namespace {

using render::ShadingMode;
using render::Term;

constexpr uint32_t kSize = 65;
const glm::vec3 V{0, 0, 1};  // towards the eye at (0, 0, 5), at the centre pixel

// The unit vector at `degrees` from +z towards +x, in the xz plane.
glm::vec3 direction(float degrees) {
    return {std::sin(glm::radians(degrees)), 0.0f, std::cos(glm::radians(degrees))};
}

std::string json(glm::vec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "[%.9g, %.9g, %.9g]", double(v.x), double(v.y), double(v.z));
    return text;
}

std::string lightAt(float degrees, const std::string& intensity = "[0.8, 0.6, 0.4]") {
    return R"({ "type": "directional", "to_light": )" + json(direction(degrees)) + R"(, "intensity": )" +
           intensity + " }";
}

std::string shiny(float n) {
    return R"("m": { "ke": [0.05, 0.1, 0.15], "ka": [0.2, 0.3, 0.4], "kd": [0.5, 0.4, 0.3],
                     "ks": [0.5, 0.6, 0.7], "shininess": )" + std::to_string(n) + " }";
}

// A box whose +z face is turned by `degrees` about y and passes through the origin, so
// the centre pixel sees that face (N = direction(degrees)) at the origin.
std::string turnedFace(float degrees) {
    return node(R"([ { "rotate": { "angle": )" + std::to_string(degrees) +
                R"(, "axis": [0, 1, 0] } }, { "translate": [0, 0, -1] }, { "scale": [2, 2, 2] } ])");
}

SceneText probeScene(float faceDegrees, float lightDegrees, float n) {
    SceneText text;
    text.materials = shiny(n);
    text.lights = lightAt(lightDegrees);
    text.children = turnedFace(faceDegrees);
    return text;
}

scene::Scene load(const SceneText& text) { return scenefile::parseScene(text.json(), "test.json"); }

glm::ivec3 centre(const SceneText& text, ShadingMode mode, Term term = Term::All) {
    return renderJson(text.json(), {.width = kSize, .height = kSize, .mode = mode, .term = term}).center();
}

class SpecularProbe : public ValidatedTest {};

TEST_F(SpecularProbe, lightAlongTheViewAxisGivesTheWholeHighlightAtEveryShininess) {
    // N = L = V: R = N, so R.V = 1 and H = N, so N.H = 1; 1^n = 1.
    for (float n : {1.0f, 8.0f, 32.0f}) {
        const SceneText text = probeScene(0, 0, n);
        const scene::Scene s = load(text);
        const scene::Material& m = s.materials[0];
        const glm::vec3 Ld = s.lights[0].intensity;
        const glm::vec3 diffuse = phongDiffuse(m, s, V);
        EXPECT_TRUE(near(centre(text, ShadingMode::Phong), toUnorm8(diffuse + m.ks * Ld))) << "n = " << n;
        EXPECT_TRUE(near(centre(text, ShadingMode::Blinn), toUnorm8(diffuse + m.ks * Ld))) << "n = " << n;
    }
}

TEST_F(SpecularProbe, faceOnBoxGetsThePowerOfTheLightsCosine) {
    // N = V = +z, L at 18 degrees: R is L mirrored about N, so R.V = cos 18; H halves
    // the angle, so N.H = cos 9.
    for (float n : {1.0f, 8.0f, 32.0f}) {
        const SceneText text = probeScene(0, 18, n);
        const scene::Scene s = load(text);
        const scene::Material& m = s.materials[0];
        const glm::vec3 Ld = s.lights[0].intensity, L = s.lights[0].toLight, N = V;
        const glm::vec3 R = 2.0f * glm::dot(N, L) * N - L;
        ASSERT_NEAR(glm::dot(R, V), std::cos(glm::radians(18.0f)), 1e-6f);
        ASSERT_NEAR(glm::dot(N, glm::normalize(L + V)), std::cos(glm::radians(9.0f)), 1e-6f);
        const glm::vec3 diffuse = phongDiffuse(m, s, N);
        const glm::vec3 phong = m.ks * Ld * std::pow(std::cos(glm::radians(18.0f)), n);
        const glm::vec3 blinn = m.ks * Ld * std::pow(std::cos(glm::radians(9.0f)), n);
        EXPECT_GT(phong.r * 255.0f, 5.0f);  // a highlight the probe can see
        EXPECT_TRUE(near(centre(text, ShadingMode::Diffuse), toUnorm8(diffuse))) << "n = " << n;
        EXPECT_TRUE(near(centre(text, ShadingMode::Phong), toUnorm8(diffuse + phong))) << "n = " << n;
        EXPECT_TRUE(near(centre(text, ShadingMode::Blinn), toUnorm8(diffuse + blinn))) << "n = " << n;
    }
}

TEST_F(SpecularProbe, turnedFaceReflectsTheLightAtTwiceItsAngle) {
    // N at 10 degrees to V = L: R = 2 (N.L) N - L is at 20 degrees, so R.V = cos 20,
    // while H = V, so N.H = cos 10. Blinn's highlight is the wider one.
    for (float n : {1.0f, 8.0f, 32.0f}) {
        const SceneText text = probeScene(10, 0, n);
        const scene::Scene s = load(text);
        const scene::Material& m = s.materials[0];
        const glm::vec3 Ld = s.lights[0].intensity, N = direction(10);
        const glm::vec3 diffuse = phongDiffuse(m, s, N);
        const glm::vec3 phong = m.ks * Ld * std::pow(std::cos(glm::radians(20.0f)), n);
        const glm::vec3 blinn = m.ks * Ld * std::pow(std::cos(glm::radians(10.0f)), n);
        EXPECT_TRUE(near(centre(text, ShadingMode::Phong), toUnorm8(diffuse + phong))) << "n = " << n;
        EXPECT_TRUE(near(centre(text, ShadingMode::Blinn), toUnorm8(diffuse + blinn))) << "n = " << n;
        // The same through the reference's general formulas.
        EXPECT_TRUE(near(centre(text, ShadingMode::Phong),
                         toUnorm8(illuminate(m, s, N, V, ShadingMode::Phong))));
    }
}

TEST_F(SpecularProbe, noSpecularFromALightBehindTheSurface) {
    // N at 70 degrees, L at 170: N.L = cos 100 < 0, yet R.V = cos 30 and N.H = cos 15
    // are positive. The light is behind the surface: no diffuse and no specular.
    for (float n : {1.0f, 8.0f}) {
        const SceneText text = probeScene(70, 170, n);
        const scene::Scene s = load(text);
        const scene::Material& m = s.materials[0];
        const glm::vec3 L = s.lights[0].toLight, N = direction(70);
        const glm::vec3 R = 2.0f * glm::dot(N, L) * N - L;
        ASSERT_LT(glm::dot(N, L), 0.0f);
        ASSERT_NEAR(glm::dot(R, V), std::cos(glm::radians(30.0f)), 1e-5f);
        ASSERT_NEAR(glm::dot(N, glm::normalize(L + V)), std::cos(glm::radians(15.0f)), 1e-5f);
        const glm::vec3 unlit = m.ke + m.ka * s.ambient;
        EXPECT_TRUE(near(centre(text, ShadingMode::Phong), toUnorm8(unlit))) << "n = " << n;
        EXPECT_TRUE(near(centre(text, ShadingMode::Blinn), toUnorm8(unlit))) << "n = " << n;
    }
}

TEST_F(SpecularProbe, noHighlightWhereTheReflectionPointsAwayFromTheEye) {
    // N at 50 degrees, L at -30: N.L = cos 80 > 0 but R, at 130 degrees, makes
    // R.V = cos 130 < 0, so max(0, R.V)^n = 0.
    const SceneText text = probeScene(50, -30, 8);
    const scene::Scene s = load(text);
    const glm::vec3 N = direction(50), L = s.lights[0].toLight;
    ASSERT_GT(glm::dot(N, L), 0.0f);
    ASSERT_LT(glm::dot(2.0f * glm::dot(N, L) * N - L, V), 0.0f);
    EXPECT_TRUE(near(centre(text, ShadingMode::Phong), toUnorm8(phongDiffuse(s.materials[0], s, N))));
}

TEST_F(SpecularProbe, zeroShininessGivesKsLdWhereverTheLightReachesTheSurface) {
    // Same geometry with n = 0: max(0, R.V)^0 is 0^0, defined as 1 (the limit of c^0),
    // so the whole lit side gets ks Ld.
    const SceneText text = probeScene(50, -30, 0);
    const scene::Scene s = load(text);
    const scene::Material& m = s.materials[0];
    const glm::vec3 N = direction(50), ksLd = m.ks * s.lights[0].intensity;
    EXPECT_TRUE(near(centre(text, ShadingMode::Phong), toUnorm8(phongDiffuse(m, s, N) + ksLd)));
    EXPECT_TRUE(near(centre(text, ShadingMode::Blinn), toUnorm8(phongDiffuse(m, s, N) + ksLd)));
}

TEST_F(SpecularProbe, zeroKsLeavesTheDiffuseImage) {
    // ks defaults to 0: a scene without specular materials looks the same in every mode.
    SceneText text;
    text.children = turnedFace(20);
    const Pixels diffuse = renderJson(text.json(), {.width = kSize, .height = kSize, .mode = ShadingMode::Diffuse});
    for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Blinn})
        EXPECT_EQ(renderJson(text.json(), {.width = kSize, .height = kSize, .mode = mode}).rgba, diffuse.rgba);
}

class TermIsolation : public ValidatedTest {};

TEST_F(TermIsolation, eachTermAloneIsItsPartOfTheEquation) {
    const SceneText text = probeScene(0, 18, 8);
    const scene::Scene s = load(text);
    const scene::Material& m = s.materials[0];
    const glm::vec3 Ld = s.lights[0].intensity, L = s.lights[0].toLight, N = V;
    const float NL = std::cos(glm::radians(18.0f)), RV = NL;  // N = V: R.V = N.L
    EXPECT_TRUE(near(centre(text, ShadingMode::Phong, Term::Emissive), toUnorm8(m.ke)));
    EXPECT_TRUE(near(centre(text, ShadingMode::Phong, Term::Ambient), toUnorm8(m.ka * s.ambient)));
    EXPECT_TRUE(near(centre(text, ShadingMode::Phong, Term::Diffuse), toUnorm8(m.kd * Ld * NL)));
    EXPECT_TRUE(near(centre(text, ShadingMode::Diffuse, Term::Diffuse), toUnorm8(m.kd * Ld * NL)));
    EXPECT_TRUE(near(centre(text, ShadingMode::Phong, Term::Specular), toUnorm8(m.ks * Ld * std::pow(RV, 8.0f))));
    EXPECT_TRUE(near(centre(text, ShadingMode::Blinn, Term::Specular),
                     toUnorm8(m.ks * Ld * std::pow(glm::dot(N, glm::normalize(L + V)), 8.0f))));
}

TEST_F(TermIsolation, aTermTheModeLeavesOutIsBlack) {
    // --shading diffuse has no specular term, --shading emissive no diffuse one.
    const SceneText text = probeScene(0, 18, 8);
    EXPECT_TRUE(near(centre(text, ShadingMode::Diffuse, Term::Specular), {0, 0, 0}, 0));
    EXPECT_TRUE(near(centre(text, ShadingMode::Emissive, Term::Diffuse), {0, 0, 0}, 0));
    EXPECT_TRUE(near(centre(text, ShadingMode::Ambient, Term::Diffuse), {0, 0, 0}, 0));
}

TEST_F(TermIsolation, separatelyRenderedTermsAddUpToTheWholeImage) {
    // A turned box and a sphere under two lights on black (so the background adds up
    // too), dim enough that no channel saturates: every pixel of the sum of the four
    // single-term images equals the all-terms image within 2/255 (one rounding each).
    SceneText text;
    text.background = "[0, 0, 0]";
    text.materials = R"("m": { "ke": [0.03, 0.05, 0.02], "ka": [0.1, 0.15, 0.2], "kd": [0.3, 0.25, 0.2],
                               "ks": [0.3, 0.3, 0.35], "shininess": 16 })";
    text.lights = lightAt(30, "[0.7, 0.6, 0.5]") + ", " + lightAt(-50, "[0.3, 0.35, 0.4]");
    text.children = node(R"([ { "translate": [-0.8, 0, 0] }, { "rotate": { "angle": 35, "axis": [1, 1, 0] } } ])") +
                    ", " + node(R"([ { "translate": [0.8, 0, 0] }, { "scale": [1.4, 1.4, 1.4] } ])", "sphere");
    for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Blinn}) {
        const RenderRequest all{.width = 96, .height = 64, .mode = mode};
        const Pixels whole = renderJson(text.json(), all);
        std::vector<int> sum(whole.rgba.size(), 0);
        for (Term term : {Term::Emissive, Term::Ambient, Term::Diffuse, Term::Specular}) {
            RenderRequest one = all;
            one.term = term;
            const Pixels part = renderJson(text.json(), one);
            for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += part.rgba[i];
        }
        int worst = 0, saturated = 0;
        for (std::size_t i = 0; i < sum.size(); ++i) {
            if (i % 4 == 3) continue;  // alpha
            saturated += whole.rgba[i] == 255;
            worst = std::max(worst, std::abs(sum[i] - int(whole.rgba[i])));
        }
        EXPECT_EQ(saturated, 0) << render::shadingModeName(mode);
        EXPECT_LE(worst, 2) << render::shadingModeName(mode);
    }
}

}  // namespace
}  // namespace vkphong::test
