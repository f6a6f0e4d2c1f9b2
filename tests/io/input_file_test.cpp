// io::readInputFile: regular files only, within the size limit, checked before reading.
#include "io_fixture.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vkphong::io {
namespace {

namespace fs = std::filesystem;

class InputFile : public IoFolder {
protected:
    void TearDown() override {
        ::unsetenv("VKPHONG_MAX_INPUT_BYTES");
        IoFolder::TearDown();
    }
};

TEST_F(InputFile, readsARegularFileWhole) {
    std::ofstream(dir / "a.txt", std::ios::binary) << std::string("ab\0c", 4);
    EXPECT_EQ(readInputFile(dir / "a.txt"), std::string("ab\0c", 4));
}

TEST_F(InputFile, followsASymlinkToARegularFile) {
    std::ofstream(dir / "a.txt") << "hello";
    fs::create_symlink(dir / "a.txt", dir / "link.txt");
    EXPECT_EQ(readInputFile(dir / "link.txt"), "hello");
}

TEST_F(InputFile, refusesACharacterDeviceBeforeReading) {
    EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: not a regular file (a character device)");
}

TEST_F(InputFile, refusesAFifoWithoutBlocking) {
    ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
    EXPECT_EQ(errorOf(dir / "pipe"), (dir / "pipe").string() + ": not a regular file (a FIFO)");
}

TEST_F(InputFile, refusesAFolder) {
    EXPECT_EQ(errorOf(dir), dir.string() + ": not a regular file (a folder)");
}

TEST_F(InputFile, namesAMissingFile) {
    EXPECT_EQ(errorOf(dir / "nope.obj"), (dir / "nope.obj").string() + ": No such file or directory");
}

TEST_F(InputFile, defaultLimitIsOneGibibyte) {
    EXPECT_EQ(inputSizeLimit(), 1024ull * 1024 * 1024);
}

TEST_F(InputFile, refusesAFileOverTheLimitAndTheLimitIsOverridable) {
    std::ofstream(dir / "big.txt") << std::string(100, 'x');
    ::setenv("VKPHONG_MAX_INPUT_BYTES", "99", 1);
    EXPECT_EQ(errorOf(dir / "big.txt"), (dir / "big.txt").string() +
                                            ": 100 bytes is over the input size limit of 99 bytes "
                                            "(set VKPHONG_MAX_INPUT_BYTES to raise it)");
    ::setenv("VKPHONG_MAX_INPUT_BYTES", "100", 1);
    EXPECT_EQ(readInputFile(dir / "big.txt").size(), 100u);
}

TEST_F(InputFile, refusesAMalformedLimit) {
    for (const char* bad : {"abc", "0", "-5", "12k"}) {
        ::setenv("VKPHONG_MAX_INPUT_BYTES", bad, 1);
        EXPECT_THROW(inputSizeLimit(), InputFileError) << bad;
    }
}

}  // namespace
}  // namespace vkphong::io
