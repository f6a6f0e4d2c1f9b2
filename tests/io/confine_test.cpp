// io/confine.h: under --confine every input resolves inside the folder, symlinks
// followed, or is refused unopened, naming the reference.
#include "io/confine.h"
#include "io/input_record.h"
#include "io_fixture.h"

#include <filesystem>
#include <fstream>

namespace vkphong::io {
namespace {

namespace fs = std::filesystem;

class Confine : public IoFolder {
protected:
    fs::path fence = dir / "uploads";
    void SetUp() override {
        IoFolder::SetUp();
        fs::create_directories(fence / "model");
        std::ofstream(fence / "model" / "mesh.bin") << "mesh";
        std::ofstream(dir / "secret") << "secret";
        confineInputs(fence);
    }
    void TearDown() override {
        confineInputs({});
        IoFolder::TearDown();
    }
    std::string outside(const fs::path& path) const {
        return path.string() + ": outside the confine folder " + fs::canonical(fence).string() + " (--confine); not read";
    }
};

TEST_F(Confine, readsAFileInsideTheFolder) {
    EXPECT_EQ(readInputFile(fence / "model" / "mesh.bin"), "mesh");
    EXPECT_EQ(readInputFile(fence / "model" / ".." / "model" / "mesh.bin"), "mesh");
}

TEST_F(Confine, refusesAReferenceOutsideNamingItAsWritten) {
    const fs::path up = fence / "model" / ".." / ".." / "secret";
    EXPECT_EQ(errorOf(up), outside(up));
    EXPECT_EQ(errorOf("/proc/self/environ"), outside("/proc/self/environ"));
    EXPECT_THROW(checkInputFile(up), InputFileError);
    EXPECT_EQ(recordedInputAt(dir / "secret"), std::nullopt);  // not even stat'ed as an input
}

TEST_F(Confine, refusesASymlinkThatPointsOut) {
    fs::create_symlink(dir / "secret", fence / "model" / "texture.png");
    fs::create_directory_symlink(dir, fence / "model" / "escape");
    EXPECT_EQ(errorOf(fence / "model" / "texture.png"), outside(fence / "model" / "texture.png"));
    EXPECT_EQ(errorOf(fence / "model" / "escape" / "secret"), outside(fence / "model" / "escape" / "secret"));
}

TEST_F(Confine, aMissingFileOutsideIsOutsideNotMissing) {
    // Else the message would tell what exists beyond the fence.
    const fs::path up = fence / ".." / "nothing-here";
    EXPECT_EQ(errorOf(up), outside(up));
    EXPECT_EQ(errorOf(fence / "nothing-here"), (fence / "nothing-here").string() + ": No such file or directory");
}

TEST_F(Confine, aFolderAllowedBeyondItIsRead) {
    fs::create_directories(dir / "shaders");
    std::ofstream(dir / "shaders" / "phong.frag") << "void main() {}";
    allowBeyondConfine(dir / "shaders");
    EXPECT_EQ(readInputFile(dir / "shaders" / "phong.frag"), "void main() {}");
    EXPECT_EQ(errorOf(dir / "secret"), outside(dir / "secret"));
}

TEST_F(Confine, theCommandsOwnOutputsAreNotFenced) {
    const OwnOutputReads scope;  // a manifest read back may lie anywhere the user put it
    EXPECT_EQ(readInputFile(dir / "secret"), "secret");
}

TEST_F(Confine, theFolderMustBeAFolder) {
    EXPECT_THROW(confineInputs(dir / "secret"), InputFileError);
    EXPECT_THROW(confineInputs(dir / "missing"), InputFileError);
}

TEST_F(Confine, anEmptyFolderLiftsTheFence) {
    confineInputs({});
    EXPECT_FALSE(inputsConfined());
    EXPECT_EQ(readInputFile(dir / "secret"), "secret");
}

}  // namespace
}  // namespace vkphong::io
