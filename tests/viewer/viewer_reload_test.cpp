// The viewer reloads when any file an imported model read changes (Scene::inputFiles:
// the .gltf, its .bin buffers and images), for a scene importing a model and for a model
// given alone; a broken buffer keeps the last good scene, and is still watched.
#include "viewer_fixture.h"

#include <cstring>

namespace vkphong::test {
namespace {

const fs::path kGltfData = fs::path(kScenes) / "../../tests/data/gltf";

// assimp's cube_0.bin with its 24 positions (the first 288 bytes, floats) scaled.
std::string scaledCubeBuffer(float factor) {
    std::string bytes = readText(kGltfData / "cube_0.bin");
    for (std::size_t i = 0; i < 24 * 3; ++i) {
        float v = 0.0f;
        std::memcpy(&v, bytes.data() + 4 * i, 4);
        v *= factor;
        std::memcpy(bytes.data() + 4 * i, &v, 4);
    }
    return bytes;
}

class ImportReload : public Viewer {
protected:
    fs::path model = dir / "model";
    void SetUp() override {
        Viewer::SetUp();
        fs::create_directories(model);
        fs::copy_file(kGltfData / "cube_0.bin", model / "cube_0.bin");
    }
    // The cube's .gltf, with an image (`tex.png`, a PNG `capture` writes) when asked.
    void writeGltf(bool withImage) const {
        std::string text = readText(kGltfData / "cube.gltf");
        if (withImage) {
            text.replace(text.find("\"buffers\""), 9,
                         R"("images": [ { "uri": "tex.png" } ], "textures": [ { "source": 0 } ], "buffers")");
            writePng(model / "tex.png", 8);
        }
        std::ofstream(model / "cube.gltf") << text;
    }
    // A real PNG, size x size, written as an editor saves.
    void writePng(const fs::path& path, int size) const {
        const fs::path out = dir / "png.png";
        const std::string side = std::to_string(size);
        const RunResult r = runCommand(VKPHONG_BINARY, {"capture", kScenes + "/robot_arm.json", "-o", out.string(),
                                                        "--width", side, "--height", side}, env());
        ASSERT_EQ(r.status, 0) << r.err;
        fs::rename(out, path);
    }
    Process start(const fs::path& scene, const fs::path& shot) const {
        std::vector<std::string> args{"view", scene.string(), "--no-ui", "--screenshot", shot.string()};
        args.insert(args.end(), kSize.begin(), kSize.end());
        return Process(vkphongBinary(), args, env());
    }
};

// (a) and (c): a scene importing the .gltf; its .bin rewritten with the cube twice as
// large reloads it; a truncated .bin is refused with its error and the last good scene
// stays; the .bin fixed again reloads once more.
TEST_F(ImportReload, aSceneReloadsWhenItsImportsBufferChangesAndKeepsTheLastGoodOneWhenItBreaks) {
    writeGltf(false);
    const fs::path scene = dir / "scene.json";
    std::ofstream(scene) << R"({ "format": "vkphong-scene/1",
        "camera": { "eye": [3, 2.5, 4.5], "center": [0, 0, 0], "up": [0, 1, 0] },
        "lighting": { "ambient": [0.2, 0.2, 0.2], "lights": [ { "type": "directional", "to_light": [1, 2, 1.5] } ] },
        "root": { "children": [ { "import": "model/cube.gltf" } ] } })";
    const Image original = capture(scene.string());
    const fs::path shot = dir / "view.png";
    Process viewer = start(scene, shot);
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();

    const std::string doubled = scaledCubeBuffer(2.0f);
    saveAs(model / "cube_0.bin", doubled);
    ASSERT_TRUE(viewer.waitForOutput("reloaded " + scene.string(), 10)) << viewer.out() << viewer.err();
    saveAs(model / "cube_0.bin", doubled.substr(0, 100));  // shorter than the buffer's byteLength
    ASSERT_TRUE(viewer.waitForError("keeping the last good scene", 10)) << viewer.err();
    EXPECT_NE(viewer.err().find("cube_0.bin: 100 bytes, but the buffer's byteLength is 720"), std::string::npos)
        << viewer.err();
    saveAs(model / "cube_0.bin", doubled);
    EXPECT_TRUE(waitForOutputCount(viewer, "reloaded " + scene.string(), 2, 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();

    const Image grown = capture(scene.string());
    EXPECT_EQ(compare(readPng(shot.string()), grown, 0).pixels, 0);
    EXPECT_GT(drawnBox(grown).pixels, drawnBox(original).pixels * 2) << "the cube doubled";
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

// (b): `view cube.gltf` alone reloads when its .bin changes and when its image does; the
// camera stays where it was fitted, so the cube scaled by 1/2 looks about half as large
// (a little less: its near corners come no closer to the eye).
TEST_F(ImportReload, aModelAloneReloadsWhenItsBufferOrImageChanges) {
    writeGltf(true);
    const fs::path gltf = model / "cube.gltf";
    const Image original = capture(gltf.string());
    const fs::path shot = dir / "view.png";
    Process viewer = start(gltf, shot);
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();

    saveAs(model / "cube_0.bin", scaledCubeBuffer(0.5f));
    ASSERT_TRUE(viewer.waitForOutput("reloaded " + gltf.string(), 10)) << viewer.out() << viewer.err();
    writePng(model / "tex.png", 4);
    EXPECT_TRUE(waitForOutputCount(viewer, "reloaded " + gltf.string(), 2, 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();

    const Difference before = drawnBox(original), after = drawnBox(readPng(shot.string()));
    ASSERT_GT(after.pixels, 0);
    const double ratio = double(after.maxY - after.minY) / (before.maxY - before.minY);
    EXPECT_GT(ratio, 0.3);
    EXPECT_LT(ratio, 0.55);
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

}  // namespace
}  // namespace vkphong::test
