// `view --screenshot` pointed at an input of the same run (tests/cli/own_input_test.cpp
// for the other commands) is refused with exit status 2 before the first frame, and the
// input keeps its bytes: the scene and shader before any window opens, the files they
// read (imports, buffers, images, .mtl, includes) once the viewer has read them.
#include "viewer_fixture.h"

#include "every_input.h"

namespace vkphong::test {
namespace {

class ViewerOwnInput : public Viewer {
protected:
    EveryInput in;
    void SetUp() override {
        Viewer::SetUp();
        in = writeEveryInput(dir / "model", VKPHONG_SHADER_DIR);
    }
    void expectRefused(const fs::path& screenshot, const fs::path& input) const {
        SCOPED_TRACE(screenshot.string());
        const std::string bytes = fileBytes(input);
        const RunResult r = vkphong({"view", in.scene.string(), "--frag", in.frag.string(), "--frames", "1",
                                     "--no-ui", "--bench", "--screenshot", screenshot.string()});
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("vkphong: error: " + screenshot.string() + ": is an input of this command ("),
                  std::string::npos)
            << r.err;
        EXPECT_EQ(r.out.find("first frame presented"), std::string::npos) << r.out;
        EXPECT_EQ(fileBytes(input), bytes);
    }
};

TEST_F(ViewerOwnInput, screenshotOverAnyInputIsRefused) {
    for (const fs::path& input : in.renderInputs(false)) expectRefused(input, input);
}

TEST_F(ViewerOwnInput, screenshotOverATextureThroughALinkIsRefused) {
    fs::create_symlink(in.image, dir / "symlink.png");
    fs::create_hard_link(in.image, dir / "hardlink.png");
    expectRefused(dir / "symlink.png", in.image);
    expectRefused(dir / "hardlink.png", in.image);
}

}  // namespace
}  // namespace vkphong::test
