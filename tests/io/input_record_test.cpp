// io/input_record.h: every file read is an input of the command, known by device and
// inode, so no output may be written over it through any name.
#include "io/input_record.h"
#include "io/output_file.h"
#include "io/sha256.h"
#include "io_fixture.h"

#include <filesystem>
#include <fstream>
#include <thread>

namespace vkphong::io {
namespace {

namespace fs = std::filesystem;

class InputRecord : public IoFolder {
protected:
    fs::path file = dir / "texture.png";
    void SetUp() override {
        IoFolder::SetUp();
        std::ofstream(file) << "texels";
    }

    static std::string refusal(const fs::path& output) {
        try {
            OutputFile(output).write(std::vector<std::uint8_t>{'x'});
        } catch (const OutputUsageError& e) {
            return e.what();
        }
        return "";
    }
};

TEST_F(InputRecord, aFileReadIsAnInputByTheNameItWasReadBy) {
    EXPECT_EQ(recordedInputAt(file), std::nullopt);
    readInputFile(file);
    EXPECT_EQ(recordedInputAt(file), file);
}

TEST_F(InputRecord, aSymlinkOrAHardLinkToAnInputIsThatInput) {
    fs::create_symlink(file, dir / "symlink.png");
    fs::create_hard_link(file, dir / "hardlink.png");
    readInputFile(file);
    EXPECT_EQ(recordedInputAt(dir / "symlink.png"), file);
    EXPECT_EQ(recordedInputAt(dir / "hardlink.png"), file);
    EXPECT_EQ(recordedInputAt(dir / "new.png"), std::nullopt);
}

TEST_F(InputRecord, aFileCheckedHashedOrDeclaredIsAnInputToo) {
    for (const char* name : {"checked", "hashed", "declared"}) std::ofstream(dir / name) << name;
    checkInputFile(dir / "checked");
    sha256HexOfFile(dir / "hashed");
    declareInput(dir / "declared");
    declareInput(dir / "missing");  // left to its reader to report
    for (const char* name : {"checked", "hashed", "declared"}) EXPECT_EQ(recordedInputAt(dir / name), dir / name);
}

TEST_F(InputRecord, theCommandsOwnOutputsReadBackAreNoInputs) {
    {
        const OwnOutputReads scope;
        readInputFile(file);
        sha256HexOfFile(file);
    }
    EXPECT_EQ(recordedInputAt(file), std::nullopt);
}

TEST_F(InputRecord, aReadOnAnotherThreadIsSeenByAll) {
    std::thread([this] { readInputFile(file); }).join();
    EXPECT_EQ(recordedInputAt(file), file);
}

TEST_F(InputRecord, anOutputOverAnInputIsRefusedThroughEveryNameAndTheInputKept) {
    fs::create_symlink(file, dir / "symlink.png");
    fs::create_hard_link(file, dir / "hardlink.png");
    readInputFile(file);
    for (const fs::path& output : {file, dir / "symlink.png", dir / "hardlink.png"})
        EXPECT_EQ(refusal(output), output.string() + ": is an input of this command (" + file.string() +
                                       "); refusing to write over it");
    EXPECT_EQ(readInputFile(file), "texels");
    EXPECT_EQ(refusal(dir / "new.png"), "");
}

TEST_F(InputRecord, refuseInputsSeesAFileReadAfterTheOutputWasMade) {
    const OutputFile output(file);  // the viewer's screenshot, made before a reload reads it
    EXPECT_NO_THROW(output.refuseInputs());
    readInputFile(file);
    EXPECT_THROW(output.refuseInputs(), OutputUsageError);
}

}  // namespace
}  // namespace vkphong::io
