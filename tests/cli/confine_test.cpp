// --confine DIR and VKPHONG_CONFINE (docs/limits.md, "Rendering untrusted files"): every
// file a command reads - scene, imports, buffers, images, .mtl, shaders and their
// includes, --params, --ref, compare's images - must resolve, symlinks followed, inside
// DIR; else exit status 2 naming the reference, and not a byte of the file is shown.
// vkphong's own shaders stay readable; unconfined, the same files are read.
#include "cli_fixture.h"
#include "every_input.h"

#include <functional>

namespace vkphong::test {
namespace {

const std::string kSecret = "TOP-SECRET-BYTES";

class Confine : public Cli {
protected:
    EveryInput in;
    fs::path fence = dir / "model", secret = dir / "secret.png";
    void SetUp() override {
        Cli::SetUp();
        in = writeEveryInput(fence, VKPHONG_SHADER_DIR);
        writeFile(secret, kTinyPng + kSecret);  // a PNG with bytes after IEND: read, it renders
    }
    std::vector<std::string> capture(std::vector<std::string> extra) const {
        std::vector<std::string> args{"capture", in.scene.string(), "--frag", in.frag.string(), "-o",
                                      (dir / "out.png").string(), "--width", "2", "--height", "2"};
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    }
    std::string outside() const {
        return ": outside the confine folder " + fs::canonical(fence).string() + " (--confine); not read";
    }
    // `command --confine fence ARGS...` and `command ARGS...` with VKPHONG_CONFINE=fence.
    std::vector<RunResult> confined(const std::vector<std::string>& command, std::vector<std::string> args) const {
        std::vector<std::string> withOption = command;
        withOption.insert(withOption.end(), {"--confine", fence.string()});
        withOption.insert(withOption.end(), args.begin(), args.end());
        args.insert(args.begin(), command.begin(), command.end());
        return {vkphong(withOption), vkphong(args, {"VKPHONG_CONFINE=" + fence.string()})};
    }
    // Confined: refused naming `reference`, in one line unless glslang adds its own after
    // a refused include. Unconfined: the same command runs to `unconfinedStatus`.
    void expectFenced(const std::vector<std::string>& args, const std::string& reference, int unconfinedStatus = 0,
                      bool oneLine = true) const {
        for (const RunResult& r : confined({args[0]}, {args.begin() + 1, args.end()})) {
            expectFailure(r, 2, reference + outside());
            EXPECT_EQ(r.err.find(kSecret), std::string::npos) << r.err;
            EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(outside()), std::string::npos) << r.err;
            if (oneLine) {
                EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
            }
        }
        const RunResult free = vkphong(args);
        EXPECT_EQ(free.status, unconfinedStatus) << free.err;
        EXPECT_EQ(free.err.find("confine"), std::string::npos) << free.err;
    }
};

TEST_F(Confine, aModelInsideTheFolderRendersWithVkphongsOwnShaders) {
    std::vector<std::string> args = capture({"--ref", in.ref.string()});
    args.insert(args.begin() + 1, {"--confine", fence.string()});
    const RunResult r = vkphong(args);
    EXPECT_NE(r.status, 2) << r.err;  // 0 or 3: the capture need not match the 2 x 2 reference
    EXPECT_TRUE(fs::exists(dir / "out.png")) << r.err;
}

TEST_F(Confine, aGltfBufferOutsideIsRefused) {
    std::string gltf = readBytes(in.gltf);
    writeFile(in.gltf, gltf.replace(gltf.find("\"model.bin\""), 11, "\"../secret.png\""));
    expectFenced(capture({}), "model.gltf: buffers[0].uri: " + (fence / "../secret.png").string());
}

TEST_F(Confine, aSymlinkedTextureLeadingOutIsRefused) {
    fs::remove(in.image);
    fs::create_symlink(secret, in.image);
    expectFenced(capture({}), "images[0].uri: " + in.image.string());
}

TEST_F(Confine, anMtllibOrMapKdOutsideIsRefused) {
    writeFile(in.obj, "mtllib ../../../../../../etc/passwd\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    expectFenced(capture({}), (fence / "../../../../../../etc/passwd").string());
    writeFile(in.obj, "mtllib mtl/textured.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl checker\nf 1 2 3\n");
    writeFile(in.mtl, "newmtl checker\nmap_Kd ../../secret.png\n");
    expectFenced(capture({}), "../../secret.png");
}

TEST_F(Confine, aShaderIncludeOutsideIsRefused) {
    writeFile(in.include, "#include \"../secret.png\"\n");
    expectFenced(capture({}), "lighting.glsl:1: " + (dir / "secret.png").string(), 2, false);  // no GLSL
}

TEST_F(Confine, theSceneParamsRefAndShaderGivenOutsideAreRefused) {
    fs::copy_file(in.scene, dir / "scene.json");
    std::vector<std::string> args = capture({});
    args[1] = (dir / "scene.json").string();
    expectFenced(args, (dir / "scene.json").string(), 2);  // its imports are not beside it
    writeFile(dir / "params.jsonl", "{\"theta\": 1}\n");
    args = capture({"--params", (dir / "params.jsonl").string()});
    args[5] = (dir / "f%d.png").string();
    expectFenced(args, (dir / "params.jsonl").string());
    expectFenced(capture({"--ref", secret.string()}), secret.string(), 3);
    fs::copy_file(in.frag, dir / "custom.frag");
    args = capture({});
    args[3] = (dir / "custom.frag").string();
    expectFenced(args, (dir / "custom.frag").string());
}

TEST_F(Confine, compareAndInfoAreFencedToo) {
    expectFenced({"compare", in.ref.string(), secret.string()}, secret.string());
    expectFenced({"info", secret.string()}, secret.string());
}

// shader check prints FILE: message lines of its own, without "vkphong: error:".
TEST_F(Confine, shaderCheckIsFencedToo) {
    fs::copy_file(in.frag, dir / "custom.frag");
    fs::copy_file(in.include, dir / "lighting.glsl");
    for (const RunResult& r : confined({"shader", "check"}, {(dir / "custom.frag").string()})) {
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err, (dir / "custom.frag").string() + outside() + "\n");
    }
    EXPECT_EQ(vkphong({"shader", "check", (dir / "custom.frag").string()}).status, 0);
}

TEST_F(Confine, theFolderMustExist) {
    std::vector<std::string> args = capture({});
    args.insert(args.begin() + 1, {"--confine", (dir / "missing").string()});
    expectFailure(vkphong(args), 2, (dir / "missing").string() + ": the confine folder is not a folder");
}

}  // namespace
}  // namespace vkphong::test
