// `vkphong inspect` as outside tools run it (docs/cli.md, "inspect"): the json matrices of
// the lecture's scenes against their closed forms, at the file's values, at --set values
// and at animation times; the text trace's pushes and pops; bad input.
#include "cli_fixture.h"
#include "test_util.h"

#include <nlohmann/json.hpp>

namespace vkphong::test {
namespace {

using nlohmann::json;

const std::string kHuman = kScenes + "/human_figure.json";
const std::string kLowerArm = "world/base/upper_arm/lower_arm";

class Inspect : public Cli {
protected:
    // The draws of `inspect SCENE --format json EXTRA...`.
    static json inspectJson(const std::string& scene, std::vector<std::string> extra = {}) {
        std::vector<std::string> args{"inspect", scene, "--format", "json"};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = vkphong(args);
        EXPECT_EQ(r.status, 0) << r.err;
        return json::parse(r.out);
    }
    static json drawOf(const json& out, const std::string& node, int geometry) {
        for (const json& draw : out.at("draws"))
            if (draw.at("node") == node && draw.at("geometry") == geometry) return draw;
        ADD_FAILURE() << "no draw of " << node << " geometry " << geometry;
        return json::object();
    }
    // The draw's model, normal matrix and determinant against the closed form `m`.
    static void expectMatrices(const json& draw, const glm::dmat4& m) {
        ASSERT_EQ(draw.at("model").size(), 16u);
        ASSERT_EQ(draw.at("normal_matrix").size(), 9u);
        for (int i = 0; i < 16; ++i) EXPECT_NEAR(draw["model"][i].get<double>(), m[i / 4][i % 4], 1e-5) << "model " << i;
        const glm::dmat3 normal = glm::inverse(glm::transpose(glm::dmat3(m)));
        for (int i = 0; i < 9; ++i)
            EXPECT_NEAR(draw["normal_matrix"][i].get<double>(), normal[i / 3][i % 3], 1e-5) << "normal_matrix " << i;
        EXPECT_NEAR(draw.at("determinant").get<double>(), glm::determinant(glm::dmat3(m)), 1e-5);
    }
};

struct Arm {
    double theta, phi, psi, h1, h2, h3;
};

// The lecture's lower arm: Ry(theta) T(0,h1,0) Rz(phi) T(0,h2,0) Rz(psi), then its box's own
// scale and lift (robot_arm.json).
glm::dmat4 lowerArmBox(const Arm& a) {
    return Ry(a.theta) * T(0, a.h1, 0) * Rz(a.phi) * T(0, a.h2, 0) * Rz(a.psi) * S(0.3, a.h3, 0.3) * T(0, 0.5, 0);
}

TEST_F(Inspect, robotArmsLowerArmIsTheLecturesProductAtTheFilesValues) {
    const json draw = drawOf(inspectJson(kRobot), kLowerArm, 1);
    expectMatrices(draw, lowerArmBox({30, 30, -50, 1, 2, 1.6}));
    EXPECT_EQ(draw.at("mesh"), "box");
    EXPECT_EQ(draw.at("material"), "lower");
    EXPECT_EQ(draw.at("depth"), 5);  // world, base, upper_arm, lower_arm, the box's own transform
    EXPECT_NEAR(draw.at("determinant").get<double>(), 0.3 * 1.6 * 0.3, 1e-6);  // rotations keep volume
    const glm::dmat4 local = T(0, 2, 0) * Rz(-50) * S(0.3, 1.6, 0.3) * T(0, 0.5, 0);
    for (int i = 0; i < 16; ++i) EXPECT_NEAR(draw["local"][i].get<double>(), local[i / 4][i % 4], 1e-5);
    EXPECT_EQ(draw.at("parameters"), json::parse(R"({"theta": 30, "h1": 1, "phi": 30, "h2": 2, "psi": -50, "h3": 1.6})"));
}

TEST_F(Inspect, robotArmsLowerArmFollowsSetValues) {
    const json out = inspectJson(kRobot, {"--set", "theta=-120", "--set", "psi=75", "--set", "h2=3.25"});
    expectMatrices(drawOf(out, kLowerArm, 1), lowerArmBox({-120, 30, 75, 1, 3.25, 1.6}));
    expectMatrices(drawOf(out, "world/base", 0), Ry(-120) * S(1.6, 1, 1.6) * T(0, 0.5, 0));
    EXPECT_EQ(out.at("max_depth"), 5);
}

// human_figure.json: the right arm turns by the negated parameters, the left by them as written.
glm::dmat4 forearm(double side, double shoulder, double elbow) {
    return T(0, 2, 0) * T(side * 0.65, 1.4, 0) * Rz(side * shoulder) * T(0, -0.8, 0) * Rz(side * elbow) *
           S(0.2, 0.7, 0.2) * T(0, -0.5, 0);
}

TEST_F(Inspect, humanFiguresForearmsAreTheirChainsProducts) {
    const json files = inspectJson(kHuman);
    expectMatrices(drawOf(files, "world/torso/left_upper_arm/left_lower_arm", 0), forearm(1, 40, 60));
    expectMatrices(drawOf(files, "world/torso/right_upper_arm/right_lower_arm", 0), forearm(-1, 15, 20));
    const json set = inspectJson(kHuman, {"--set", "right_shoulder=100", "--set", "right_elbow=135"});
    const json draw = drawOf(set, "world/torso/right_upper_arm/right_lower_arm", 0);
    expectMatrices(draw, forearm(-1, 100, 135));
    EXPECT_EQ(draw.at("depth"), 5);  // world, torso, upper arm, lower arm, the box's own transform
}

// robot_arm_animated.json: theta -180 to 180 over 8 s (linear); phi and psi pass their keys
// at 2 s (70, -100) and 6 s (-40, -90).
TEST_F(Inspect, timeMovesTheAnimatedArm) {
    const std::string scene = kScenes + "/robot_arm_animated.json";
    expectMatrices(drawOf(inspectJson(scene, {"--time", "2"}), kLowerArm, 1), lowerArmBox({-90, 70, -100, 1, 2, 1.6}));
    const json six = inspectJson(scene, {"--time", "6"});
    expectMatrices(drawOf(six, kLowerArm, 1), lowerArmBox({90, -40, -90, 1, 2, 1.6}));
    EXPECT_EQ(six.at("time"), 6);
}

TEST_F(Inspect, textTraceBalancesItsPushesAndNamesParameters) {
    const RunResult r = vkphong({"inspect", kRobot});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    int open = 0, deepest = 0, draws = 0;
    while (std::getline(lines, line)) {
        const std::size_t indent = line.find_first_not_of(' ');
        if (indent == std::string::npos) continue;
        const std::string word = line.substr(indent);
        if (word.starts_with("push")) {
            EXPECT_EQ(indent, 2u * open) << line;
            deepest = std::max(deepest, ++open);
        } else if (word == "pop") {
            EXPECT_EQ(indent, 2u * --open) << line;
            ASSERT_GE(open, 0) << "a pop with no push open";
        } else if (word.starts_with("draw ")) {
            ++draws;
        }
    }
    EXPECT_EQ(open, 0);
    EXPECT_EQ(deepest, 5);
    EXPECT_EQ(draws, 6);
    EXPECT_NE(r.out.find("\n// 6 draws, max depth 5\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("    rotate(theta=30, 0, 1, 0)\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("draw mesh=box material=lower  // " + kLowerArm + " geometry 1, depth 5\n"), std::string::npos);
}

TEST_F(Inspect, glOutputCallsTheLecturesFunctions) {
    const RunResult r = vkphong({"inspect", kRobot, "--format", "gl", "--set", "theta=45"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("    glRotatef(45.0f, 0.0f, 1.0f, 0.0f);  /* theta=45 */\n"), std::string::npos) << r.out;
    // The material's index in file order (ground 0, base 1, upper 2, lower 3, joint 4) is the argument.
    EXPECT_NE(r.out.find("draw_box(2);  /* upper, depth 4 */"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("draw_box(3);  /* lower, depth 5 */"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("draw_sphere(4);  /* joint, depth 5 */"), std::string::npos) << r.out;
    std::size_t pushes = 0, pops = 0;
    for (std::size_t at = 0; (at = r.out.find("glPushMatrix();", at)) != std::string::npos; ++at) ++pushes;
    for (std::size_t at = 0; (at = r.out.find("glPopMatrix();", at)) != std::string::npos; ++at) ++pops;
    EXPECT_EQ(pushes, pops);
    EXPECT_EQ(pushes, 5u + 6u);  // five nodes, six geometries with their own transforms
}

TEST_F(Inspect, aBadSceneExitsTwoNamingTheFileAndPrintsNothing) {
    const fs::path bad = write("broken.json", R"({"format": "vkphong-scene/1", "root": {)");
    const RunResult r = vkphong({"inspect", bad.string(), "--format", "json"});
    expectFailure(r, 2, "broken.json");
    EXPECT_EQ(r.out, "");
    expectFailure(vkphong({"inspect", kRobot, "--set", "elbow=3"}), 2, "elbow");
    expectFailure(vkphong({"inspect", kRobot, "--format", "svg"}), 2, "svg: unknown format");
}

}  // namespace
}  // namespace vkphong::test
