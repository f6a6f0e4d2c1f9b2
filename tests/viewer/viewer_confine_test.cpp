// `view --confine DIR` (docs/limits.md, "Rendering untrusted files"): a reload is read
// through the same fence as the first load, so an edit that makes the model reach
// outside DIR is refused, naming the reference, and the last good scene stays.
#include "viewer_fixture.h"

#include "every_input.h"

namespace vkphong::test {
namespace {

using ViewerConfine = Viewer;

TEST_F(ViewerConfine, aReloadReachingOutsideTheFolderIsRefusedAndTheLastGoodSceneStays) {
    const EveryInput in = writeEveryInput(dir / "model", VKPHONG_SHADER_DIR);
    writeFile(dir / "outside.bin", triangleBuffer());
    std::vector<std::string> args{"view", "--confine", (dir / "model").string(), in.scene.string(), "--no-ui"};
    args.insert(args.end(), kSize.begin(), kSize.end());
    Process viewer(vkphongBinary(), args, env());
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();

    std::string gltf = readText(in.gltf);
    saveAs(in.gltf, gltf.replace(gltf.find("\"model.bin\""), 11, "\"../outside.bin\""));
    ASSERT_TRUE(viewer.waitForError("keeping the last good scene", 10)) << viewer.err();
    EXPECT_NE(viewer.err().find("model.gltf: buffers[0].uri: " + (dir / "model" / "../outside.bin").string() +
                                ": outside the confine folder " + fs::canonical(dir / "model").string()),
              std::string::npos)
        << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

}  // namespace
}  // namespace vkphong::test
