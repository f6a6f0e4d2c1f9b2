// vkphong probe SCENE --pixel X,Y (docs/cli.md, "probe"): the terms the GPU reports at a
// pixel against the CPU evaluation of the lecture's equation
//     I = ke + ka La + sum_i att_i spot_i (kd Ld max(0, L.N) + specular)
// within 1e-5, for faces whose N and V are known: the images are 65 x 65, so the centre
// pixel's centre is on the view axis and sees the origin from (0, 0, 5), V = +z. Then the
// draw picked where two boxes overlap, the background, rgba8 against the sum and the
// captured PNG, the text table, and each refusal.
#include "cli_fixture.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <tuple>

namespace vkphong::test {
namespace {

using nlohmann::json;

constexpr int kSize = 65, kCentre = kSize / 2;
constexpr float kTolerance = 1e-5f;

// The material and ambient light of every scene here, as the CPU side reads them.
const glm::vec3 ke{0.05f, 0.1f, 0.15f}, ka{0.2f, 0.3f, 0.4f}, kd{0.5f, 0.4f, 0.3f}, ks{0.5f, 0.6f, 0.7f};
constexpr float kShininess = 8.0f;
const glm::vec3 La{0.25f, 0.5f, 0.75f}, Ld{0.8f, 0.6f, 0.4f}, Ld2{0.3f, 0.5f, 0.7f};

std::string text(glm::vec3 v) {
    char out[96];
    std::snprintf(out, sizeof out, "[%.9g, %.9g, %.9g]", double(v.x), double(v.y), double(v.z));
    return out;
}

// The unit vector at `degrees` from +z towards +x.
glm::vec3 direction(float degrees) { return {std::sin(glm::radians(degrees)), 0.0f, std::cos(glm::radians(degrees))}; }

std::string directional(glm::vec3 toLight, glm::vec3 intensity) {
    return R"({ "type": "directional", "to_light": )" + text(toLight) + R"(, "intensity": )" + text(intensity) + " }";
}

// A scene seen from (0, 0, 5) looking at the origin, lit by `lights` (JSON, comma separated).
std::string sceneJson(const std::string& lights, const std::string& children, const std::string& more = "") {
    return R"({ "format": "vkphong-scene/1",
      "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 30, "near": 0.1, "far": 100 },
      "background": [0.11, 0.2, 0.42],
      "lighting": { "ambient": )" + text(La) + R"(, "lights": [ )" + lights + R"( ] },
      "materials": { "m": { "ke": )" + text(ke) + R"(, "ka": )" + text(ka) + R"(, "kd": )" + text(kd) +
           R"(, "ks": )" + text(ks) + R"(, "shininess": )" + std::to_string(kShininess) + " }" + more + R"( },
      "root": { "name": "root", "children": [ )" + children + " ] } }";
}

// A box whose +z face, turned by `degrees` about y, passes through the origin: the centre
// pixel sees that face there, N = direction(degrees).
std::string turnedFace(float degrees, const std::string& name = "face") {
    return R"({ "name": ")" + name + R"(", "transform": [ { "rotate": { "angle": )" + std::to_string(degrees) +
           R"(, "axis": [0, 1, 0] } }, { "translate": [0, 0, -1] }, { "scale": [2, 2, 2] } ],
        "geometry": [ { "mesh": "box", "material": "m" } ] })";
}

glm::vec3 vec(const json& v) { return {v.at(0).get<float>(), v.at(1).get<float>(), v.at(2).get<float>()}; }

::testing::AssertionResult near(glm::vec3 actual, glm::vec3 expected, float tolerance = kTolerance) {
    const glm::vec3 d = glm::abs(actual - expected);
    if (d.x <= tolerance && d.y <= tolerance && d.z <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << text(actual) << " is not within " << tolerance << " of " << text(expected);
}

class Probe : public Cli {
protected:
    RunResult run(const fs::path& scene, int x, int y, std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"probe", scene.string(), "--pixel", std::to_string(x) + "," + std::to_string(y),
                                      "--width", std::to_string(kSize), "--height", std::to_string(kSize)};
        args.insert(args.end(), extra.begin(), extra.end());
        return vkphong(args);
    }
    json probe(const fs::path& scene, int x, int y, std::vector<std::string> extra = {}) const {
        extra.insert(extra.end(), {"--format", "json"});
        const RunResult r = run(scene, x, y, extra);
        EXPECT_EQ(r.status, 0) << r.err;
        return r.status == 0 ? json::parse(r.out) : json::object();
    }
    json centre(const std::string& sceneText, std::vector<std::string> extra = {}) {
        return probe(write("scene.json", sceneText), kCentre, kCentre, std::move(extra));
    }
};

TEST_F(Probe, jsonHoldsTheContractsFieldsForACoveredPixel) {
    const json p = centre(sceneJson(directional({0, 0, 1}, Ld), turnedFace(0)));
    ASSERT_EQ(p.at("rgba8").size(), 4u);
    for (const json& byte : p["rgba8"]) EXPECT_TRUE(byte.is_number_unsigned());
    EXPECT_EQ(p["draw"], json({{"index", 0}, {"node", "root/face"}, {"geometry", 0}, {"mesh", "box"}, {"material", "m"}}));
    EXPECT_EQ(p.at("position").size(), 3u);
    EXPECT_EQ(p.at("normal").size(), 3u);
    const json& t = p.at("terms");
    for (const char* key : {"ke", "ambient", "sum"}) EXPECT_EQ(t.at(key).size(), 3u) << key;
    for (const char* key : {"diffuse", "specular"}) {
        ASSERT_EQ(t.at(key).size(), 1u) << key;  // one light
        EXPECT_EQ(t[key][0].size(), 3u) << key;
    }
    EXPECT_EQ(p["pixel"], json({kCentre, kCentre}));
    EXPECT_EQ(p["size"], json({kSize, kSize}));
    EXPECT_EQ(p["mode"], "diffuse");
}

// I's diffuse-mode terms for a face of normal N under the two lights, checked term by term.
void expectDiffuseTerms(const json& p, glm::vec3 N, glm::vec3 L1, glm::vec3 L2) {
    const json& t = p.at("terms");
    EXPECT_TRUE(near(vec(p["normal"]), N));
    EXPECT_TRUE(near(vec(p["position"]), glm::vec3(0.0f)));
    EXPECT_TRUE(near(vec(t["ke"]), ke));
    EXPECT_TRUE(near(vec(t["ambient"]), ka * La));
    const glm::vec3 d1 = kd * Ld * std::max(0.0f, glm::dot(L1, N)), d2 = kd * Ld2 * std::max(0.0f, glm::dot(L2, N));
    EXPECT_TRUE(near(vec(t["diffuse"][0]), d1));
    EXPECT_TRUE(near(vec(t["diffuse"][1]), d2));
    EXPECT_TRUE(near(vec(t["specular"][0]), glm::vec3(0.0f)));  // the diffuse mode has none
    EXPECT_TRUE(near(vec(t["sum"]), ke + ka * La + d1 + d2));
}

TEST_F(Probe, faceOnAndTiltedFacesGetEachTermOfTheEquationUnderTwoDirectionalLights) {
    // L2 at -80 degrees: the face turned by +25 is 105 degrees from it, so max(0, L.N) = 0.
    const glm::vec3 L1 = direction(20), L2 = direction(-80);
    for (const float degrees : {0.0f, 25.0f, -35.0f}) {
        SCOPED_TRACE("face turned " + std::to_string(degrees) + " degrees");
        const json p = centre(sceneJson(directional(L1, Ld) + ", " + directional(L2, Ld2), turnedFace(degrees)));
        expectDiffuseTerms(p, direction(degrees), L1, L2);
        EXPECT_EQ(p["lights"].size(), 2u);
    }
}

TEST_F(Probe, phongAndBlinnSpecularAreTheClosedFormAtTheCentre) {
    // N at 10 degrees to V = L = +z: R = 2 (N.L) N - L is at 20 degrees, so R.V = cos 20;
    // H = V, so N.H = cos 10.
    const std::string scene = sceneJson(directional({0, 0, 1}, Ld), turnedFace(10));
    const float NL = std::cos(glm::radians(10.0f));
    const glm::vec3 diffuse = kd * Ld * NL;
    const json phong = centre(scene, {"--shading", "phong"});
    const glm::vec3 phongTerm = ks * Ld * std::pow(std::cos(glm::radians(20.0f)), kShininess);
    EXPECT_TRUE(near(vec(phong["terms"]["diffuse"][0]), diffuse));
    EXPECT_TRUE(near(vec(phong["terms"]["specular"][0]), phongTerm));
    EXPECT_TRUE(near(vec(phong["terms"]["sum"]), ke + ka * La + diffuse + phongTerm));
    const json blinn = centre(scene, {"--shading", "blinn"});
    EXPECT_TRUE(near(vec(blinn["terms"]["specular"][0]), ks * Ld * std::pow(std::cos(glm::radians(10.0f)), kShininess)));
    EXPECT_EQ(blinn["mode"], "blinn");
}

TEST_F(Probe, aPointLightsTermsAreAttenuatedByItsDistance) {
    // The light at (2, 0, 2): d = sqrt 8 from the origin, L = (1, 0, 1) / sqrt 2 on N = +z.
    const glm::vec3 k{1.0f, 0.5f, 0.25f}, position{2, 0, 2};
    const float d = std::sqrt(8.0f), att = 1.0f / (k.x + k.y * d + k.z * d * d);
    const std::string light = R"({ "type": "point", "position": )" + text(position) + R"(, "attenuation": )" +
                              text(k) + R"(, "intensity": )" + text(Ld) + " }";
    const json p = centre(sceneJson(light, turnedFace(0)), {"--shading", "phong"});
    const glm::vec3 N{0, 0, 1}, L = glm::normalize(position), V{0, 0, 1};
    EXPECT_TRUE(near(vec(p["terms"]["diffuse"][0]), kd * Ld * att * glm::dot(L, N)));
    const glm::vec3 R = 2.0f * glm::dot(N, L) * N - L;
    EXPECT_TRUE(near(vec(p["terms"]["specular"][0]), ks * Ld * att * std::pow(glm::dot(R, V), kShininess)));
    EXPECT_TRUE(near(vec(p["lights"][0]["L"]), L));
    EXPECT_EQ(p["lights"][0]["type"], "point");
}

TEST_F(Probe, aSpotLightsExponentWeighsItInsideItsConeAndOutsideItNothing) {
    // A spot at (0, 0, 3) pointing 20 degrees off -z: the origin is 20 degrees off its axis.
    const glm::vec3 D = -direction(20), k{1.0f, 0.1f, 0.0f};
    const float att = 1.0f / (k.x + k.y * 3.0f), exponent = 4.0f;
    const auto spot = [&](float cutoff) {
        return R"({ "type": "spot", "position": [0, 0, 3], "direction": )" + text(D) + R"(, "cutoff": )" +
               std::to_string(cutoff) + R"(, "exponent": )" + std::to_string(exponent) + R"(, "attenuation": )" +
               text(k) + R"(, "intensity": )" + text(Ld) + " }";
    };
    const float factor = std::pow(std::cos(glm::radians(20.0f)), exponent);  // L = +z, N.L = 1
    const json inside = centre(sceneJson(spot(30), turnedFace(0)));
    EXPECT_TRUE(near(vec(inside["terms"]["diffuse"][0]), kd * Ld * att * factor));
    const json outside = centre(sceneJson(spot(15), turnedFace(0)));
    EXPECT_TRUE(near(vec(outside["terms"]["diffuse"][0]), glm::vec3(0.0f)));
    EXPECT_TRUE(near(vec(outside["terms"]["sum"]), ke + ka * La));
}

TEST_F(Probe, whereTwoBoxesOverlapTheNearOneIsReportedWhicheverIsDrawnFirst) {
    const auto box = [](const char* name, float z) {
        return R"({ "name": ")" + std::string(name) + R"(", "transform": [ { "translate": [0, 0, )" +
               std::to_string(z) + R"(] }, { "scale": [2, 2, 2] } ], "geometry": [ { "mesh": "box", "material": ")" +
               name + R"(" } ] })";
    };
    const std::string materials = R"(, "near": { "kd": [0.9, 0.1, 0.1] }, "far": { "kd": [0.1, 0.1, 0.9] })";
    for (const bool nearFirst : {true, false}) {
        SCOPED_TRACE(nearFirst ? "near box drawn first" : "far box drawn first");
        const std::string children = nearFirst ? box("near", 1) + ", " + box("far", -1) : box("far", -1) + ", " + box("near", 1);
        const json p = centre(sceneJson(directional({0, 0, 1}, Ld), children, materials));
        EXPECT_EQ(p["draw"]["node"], "root/near");
        EXPECT_EQ(p["draw"]["material"], "near");
        EXPECT_EQ(p["draw"]["index"], nearFirst ? 0 : 1);
        EXPECT_NEAR(p["depth"].get<float>(), 3.0f, kTolerance);  // the near box's front face, z = 2
        EXPECT_NEAR(p["position"][2].get<float>(), 2.0f, kTolerance);
    }
}

TEST_F(Probe, aBackgroundPixelHasNoDrawNoTermsAndTheBackgroundColour) {
    const json p = probe(write("scene.json", sceneJson(directional({0, 0, 1}, Ld), turnedFace(0))), 0, 0);
    EXPECT_TRUE(p.at("draw").is_null());
    EXPECT_TRUE(p.at("terms").is_null());
    EXPECT_TRUE(p.at("position").is_null());
    EXPECT_EQ(p["rgba8"], json({28, 51, 107, 255}));  // round(255 * (0.11, 0.2, 0.42))
}

TEST_F(Probe, rgba8IsTheClampedSumInEightBitsAndTheCapturedPixel) {
    // Bright enough that red clips: kd.r Ld.r = 0.5 * 2.4 > 1.
    const fs::path scene = write("scene.json", sceneJson(directional(direction(20), {2.4f, 0.6f, 0.4f}), turnedFace(25)));
    const Image image = captureImage(scene, "c.png", kSize, kSize);
    for (const auto& [x, y] : {std::pair{kCentre, kCentre}, {20, 40}, {44, 28}}) {
        const json p = probe(scene, x, y);
        ASSERT_FALSE(p["terms"].is_null()) << x << "," << y;
        const glm::vec3 sum = vec(p["terms"]["sum"]);
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(p["rgba8"][c].get<int>(), std::lround(std::clamp(sum[c], 0.0f, 1.0f) * 255.0f)) << x << "," << y;
            EXPECT_EQ(p["rgba8"][c].get<int>(), image.channel(x, y, c)) << x << "," << y;
        }
        EXPECT_EQ(p["clamped"], json({"r"})) << x << "," << y;
    }
}

// The line of `out` that begins with `start` ("" if none).
std::string lineStarting(const std::string& out, const std::string& start) {
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(start, 0) == 0) return line;
    return "";
}

std::string channels(glm::vec3 v) {
    char out[96];
    std::snprintf(out, sizeof out, "%10.6f %10.6f %10.6f", double(v.r), double(v.g), double(v.b));
    return out;
}

TEST_F(Probe, textShowsTheEquationLineByLineWithTheSumAndTheByte) {
    const fs::path scene = write("scene.json", sceneJson(directional({0, 0, 1}, Ld), turnedFace(10)));
    const RunResult r = run(scene, kCentre, kCentre, {"--shading", "phong"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json p = probe(scene, kCentre, kCentre, {"--shading", "phong"});
    EXPECT_NE(lineStarting(r.out, "draw 0: node root/face, geometry 0, mesh box, material m"), "") << r.out;
    EXPECT_NE(lineStarting(r.out, "I = ke + ka La + sum_i (kd Ld max(0, L.N) + ks Ld max(0, R.V)^n)"), "") << r.out;
    // Each term on its own line with its three channels, as the JSON has them.
    const json& t = p["terms"];
    const std::pair<std::string, glm::vec3> lines[] = {{"  ke ", vec(t["ke"])},
                                                       {"+ ka La ", vec(t["ambient"])},
                                                       {"+   kd Ld max(0, L.N) ", vec(t["diffuse"][0])},
                                                       {"+   ks Ld max(0, R.V)^n ", vec(t["specular"][0])},
                                                       {"= I ", vec(t["sum"])}};
    for (const auto& [start, value] : lines) {
        const std::string line = lineStarting(r.out, start);
        EXPECT_NE(line.find(channels(value)), std::string::npos) << start << ": " << channels(value) << "\n" << r.out;
    }
    const std::string bytes = lineStarting(r.out, "  8-bit, as written (rgba8)");
    EXPECT_NE(bytes.find(std::to_string(p["rgba8"][0].get<int>())), std::string::npos) << r.out;
    EXPECT_NE(bytes.find("alpha 255"), std::string::npos) << r.out;
}

TEST_F(Probe, termLeavesOnlyItsTermAndSamplesSayWhatRgba8IsThen) {
    const fs::path scene = write("scene.json", sceneJson(directional(direction(20), Ld), turnedFace(0)));
    const json diffuse = probe(scene, kCentre, kCentre, {"--term", "diffuse"});
    EXPECT_TRUE(near(vec(diffuse["terms"]["ke"]), glm::vec3(0.0f)));
    EXPECT_TRUE(near(vec(diffuse["terms"]["ambient"]), glm::vec3(0.0f)));
    EXPECT_TRUE(near(vec(diffuse["terms"]["sum"]), kd * Ld * std::cos(glm::radians(20.0f))));
    const json multi = probe(scene, kCentre, kCentre, {"--samples", "4"});
    EXPECT_EQ(multi["samples"], 4);
    ASSERT_EQ(multi["notes"].size(), 1u);
    EXPECT_NE(multi["notes"][0].get<std::string>().find("resolved"), std::string::npos);
    const Image image = captureImage(scene, "c.png", kSize, kSize, {"--samples", "4"});
    for (int c = 0; c < 3; ++c) EXPECT_EQ(multi["rgba8"][c].get<int>(), image.channel(kCentre, kCentre, c));
}

TEST_F(Probe, pointsAndLinesReportOnlyTheirSumWithNoNormalAndSaySo) {
    // The glTF's points and wire square: the first pixel of the capture that is not background.
    const fs::path model = fs::path(VKPHONG_TEST_DATA_DIR) / "gltf/points_and_lines.gltf";
    const Image image = captureImage(model, "c.png", kSize, kSize);
    int x = 0, y = 0;
    const auto background = [&](int px, int py) {
        for (int c = 0; c < 3; ++c)
            if (image.channel(px, py, c) != image.channel(0, 0, c)) return false;
        return true;
    };
    while (y < kSize && background(x, y)) std::tie(x, y) = x + 1 < kSize ? std::pair(x + 1, y) : std::pair(0, y + 1);
    ASSERT_LT(y, kSize) << "nothing drawn";
    const json p = probe(model, x, y);
    ASSERT_FALSE(p["draw"].is_null());
    EXPECT_TRUE(p["normal"].is_null());
    EXPECT_TRUE(p["terms"]["ke"].is_null());
    EXPECT_TRUE(p["terms"]["diffuse"].is_null());
    EXPECT_EQ(p["terms"]["sum"].size(), 3u);
    EXPECT_EQ(p["color"], "srgb");  // a model file alone
    const std::string notes = p["notes"].dump();
    EXPECT_TRUE(notes.find(" is points, ") != std::string::npos || notes.find(" is lines, ") != std::string::npos)
        << notes;
    EXPECT_NE(notes.find("sRGB-encoded"), std::string::npos) << notes;
}

TEST_F(Probe, aPixelOutsideTheImageOrMalformedIsRefusedNamingPixel) {
    const fs::path scene = write("scene.json", sceneJson(directional({0, 0, 1}, Ld), turnedFace(0)));
    expectFailure(run(scene, kSize, 3), 2, "--pixel 65,3: outside the 65x65 image");
    expectFailure(vkphong({"probe", scene.string(), "--pixel", "3;4"}), 2, "--pixel 3;4: expected X,Y");
    const RunResult missing = vkphong({"probe", scene.string()});
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("--pixel"), std::string::npos) << missing.err;
    EXPECT_TRUE(missing.out.empty());
}

TEST_F(Probe, customShadersAndGouraudAreRefusedSayingWhy) {
    const fs::path scene = write("scene.json", sceneJson(directional({0, 0, 1}, Ld), turnedFace(0)));
    const fs::path frag = write("x.frag", "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1); }\n");
    const fs::path vert = write("x.vert", "#version 460\nvoid main() { gl_Position = vec4(0); }\n");
    expectFailure(run(scene, 1, 1, {"--frag", frag.string()}), 2, "--frag: not with probe");
    expectFailure(run(scene, 1, 1, {"--vert", vert.string()}), 2, "--vert: not with probe");
    expectFailure(run(scene, 1, 1, {"--interpolation", "gouraud"}), 2, "--interpolation gouraud:");
    const RunResult format = run(scene, 1, 1, {"--format", "yaml"});
    EXPECT_EQ(format.status, 2);
    EXPECT_NE(format.err.find("--format"), std::string::npos) << format.err;
}

}  // namespace
}  // namespace vkphong::test
