// The fixture of the end-to-end tests: build/vkphong run as outside tools run it, in a
// fresh temporary folder per test.
#pragma once

#include "png_compare.h"
#include "run_command.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace vkphong::test {

namespace fs = std::filesystem;

inline const std::string kScenes = VKPHONG_SCENES;
inline const std::string kRobot = kScenes + "/robot_arm.json";

inline std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

class Cli : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() /
                   ("vkphong-cli-" + std::to_string(::getpid()) + "-" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override { fs::create_directories(dir); }
    void TearDown() override { fs::remove_all(dir); }

    // VKPHONG_TEST_BINARY runs the tests against another build (an older one, to see a
    // new test fail there).
    static RunResult vkphong(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
        const char* other = std::getenv("VKPHONG_TEST_BINARY");
        return runCommand(other && *other ? other : VKPHONG_BINARY, args, env);
    }
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name) << text;
        return dir / name;
    }
    // `text` with its CAMERA placeholder replaced by `camera`, written as `name`.
    fs::path writeWithCamera(const std::string& name, std::string text, const std::string& camera) const {
        text.replace(text.find("CAMERA"), 6, camera);
        return write(name, text);
    }
    // `capture SCENE -o DIR/OUT --width W --height H EXTRA...`, the PNG read back.
    Image captureImage(const fs::path& scene, const std::string& out, int width, int height,
                       std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"capture", scene.string(), "-o", (dir / out).string(), "--width",
                                      std::to_string(width), "--height", std::to_string(height)};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = vkphong(args);
        EXPECT_EQ(r.status, 0) << r.err;
        return readPng((dir / out).string());
    }
    std::size_t filesInDir() const {
        return std::distance(fs::directory_iterator(dir), fs::directory_iterator());
    }
    // A failed run: the status, a one-line "vkphong: error:" message holding `needle`.
    static void expectFailure(const RunResult& r, int status, const std::string& needle) {
        EXPECT_EQ(r.status, status) << r.err;
        EXPECT_EQ(r.err.rfind("vkphong: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("validation:"), std::string::npos) << r.err;
    }
};

}  // namespace vkphong::test
