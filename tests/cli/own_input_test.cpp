// No output of a command may be one of its inputs (docs/limits.md, "Outputs: nothing is
// destroyed"): every output option of every command, pointed at each input of the same
// command - by its path, through a symlink, through a hard link - is refused with exit
// status 2 before anything is rendered or written, and the input keeps its bytes.
#include "cli_fixture.h"
#include "every_input.h"

#include <functional>
#include <map>

namespace vkphong::test {
namespace {

enum class Via { Path, Symlink, HardLink };

const char* nameOf(Via via) { return via == Via::Path ? "path" : via == Via::Symlink ? "symlink" : "hard link"; }

const std::vector<Via> kEveryWay{Via::Path, Via::Symlink, Via::HardLink};
const std::vector<Via> kLinks{Via::Symlink, Via::HardLink};  // a derived name can only be a link

// One output option of one command.
struct OutputOption {
    std::vector<Via> ways;
    std::filesystem::path linkAt;  // where a link to the input is made
    // The command line, given the path that names the input (the input, or the link).
    std::function<std::vector<std::string>(const std::filesystem::path& output)> args;
};

class OwnInput : public Cli {
protected:
    EveryInput in;
    void SetUp() override {
        Cli::SetUp();
        in = writeEveryInput(dir / "model", VKPHONG_SHADER_DIR);
    }

    std::vector<std::string> capture(std::vector<std::string> extra) const {
        std::vector<std::string> args{"capture", in.scene.string(), "--frag", in.frag.string(),
                                      "--width", "2", "--height", "2"};
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    }

    // Every file under the folder with its bytes: what a refused run must leave as it was.
    std::map<std::string, std::string> everyFile() const {
        std::map<std::string, std::string> files;
        for (const auto& entry : fs::recursive_directory_iterator(dir))
            files[entry.path().string()] = fs::is_symlink(entry.symlink_status())
                                               ? "-> " + fs::read_symlink(entry.path()).string()
                                               : entry.is_regular_file() ? readBytes(entry.path()) : "";
        return files;
    }

    fs::path pointAt(const fs::path& input, Via via, const fs::path& at) const {
        if (via == Via::Path) return input;
        fs::remove(at);
        if (via == Via::Symlink) fs::create_symlink(input, at);
        else fs::create_hard_link(input, at);
        return at;
    }

    void expectEveryInputRefused(const OutputOption& option, const std::vector<fs::path>& inputs) const {
        for (const fs::path& input : inputs) {
            for (const Via via : option.ways) {
                SCOPED_TRACE(input.filename().string() + " by " + nameOf(via));
                const fs::path output = pointAt(input, via, option.linkAt);
                const std::map<std::string, std::string> before = everyFile();
                const RunResult r = vkphong(option.args(output));
                expectFailure(r, 2, ": is an input of this command (");
                EXPECT_NE(r.err.find(input.filename().string() + "); refusing to write over it"), std::string::npos)
                    << r.err;
                EXPECT_EQ(everyFile(), before);  // the input's bytes, and nothing new
                fs::remove(option.linkAt);
            }
        }
    }
};

TEST_F(OwnInput, captureOutputIsNeverAnInput) {
    expectEveryInputRefused({kEveryWay, dir / "out.png",
                             [&](const fs::path& out) {
                                 return capture({"-o", out.string(), "--ref", in.ref.string()});
                             }},
                            in.renderInputs(true));
}

// OUT-diff.png beside OUT, written on a mismatch after the render: refused before it.
TEST_F(OwnInput, captureHeatMapIsNeverAnInput) {
    expectEveryInputRefused({kLinks, dir / "heat-diff.png",
                             [&](const fs::path&) {
                                 return capture({"-o", (dir / "heat.png").string(), "--ref", in.ref.string()});
                             }},
                            in.renderInputs(true));
}

TEST_F(OwnInput, batchFramesAreNeverAnInput) {
    std::vector<fs::path> inputs = in.renderInputs(false);
    inputs.push_back(in.params);
    expectEveryInputRefused({kLinks, dir / "frame0.png",
                             [&](const fs::path&) {
                                 return capture({"--params", in.params.string(), "-o", (dir / "frame%d.png").string()});
                             }},
                            inputs);
}

// Issue 17 item 3: --manifest over --params appended lines to the parameter file.
TEST_F(OwnInput, batchManifestIsNeverAnInput) {
    std::vector<fs::path> inputs = in.renderInputs(false);
    inputs.push_back(in.params);
    expectEveryInputRefused({kEveryWay, dir / "manifest.jsonl",
                             [&](const fs::path& manifest) {
                                 return capture({"--params", in.params.string(), "-o",
                                                 (dir / "frame%d.png").string(), "--manifest", manifest.string()});
                             }},
                            inputs);
}

// What a batch reads back to resume is its own output, not an input: a frame found
// incomplete is rendered over, and the manifest appended to.
TEST_F(OwnInput, aResumedBatchWritesOverWhatItReadBack) {
    const fs::path manifest = dir / "manifest.jsonl";
    const std::vector<std::string> args = capture({"--sweep", "theta=0:10:2", "-o", (dir / "frame%d.png").string(),
                                                   "--manifest", manifest.string(), "--skip-existing"});
    ASSERT_EQ(vkphong(args).status, 0);
    writeFile(dir / "frame1.png", readBytes(dir / "frame1.png").substr(0, 40));  // cut short by a kill
    const RunResult r = vkphong(args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readPng((dir / "frame1.png").string()).width, 2);
    EXPECT_NE(readBytes(manifest).find("frame1.png"), std::string::npos);
}

TEST_F(OwnInput, compareDiffIsNeverAnInput) {
    const fs::path a = dir / "a.png", b = dir / "b.png";
    writeFile(a, kTinyPng);
    writeFile(b, kTinyPng);
    expectEveryInputRefused({kEveryWay, dir / "diff.png",
                             [&](const fs::path& diff) {
                                 return std::vector<std::string>{"compare", a.string(), b.string(), "--diff",
                                                                 diff.string()};
                             }},
                            {a, b});
}

}  // namespace
}  // namespace vkphong::test
