// The fixture of the viewer tests: `vkphong view` in a real window on an Xvfb display
// of the test's own, and `capture` of the same scene to compare with.
#pragma once

#include "png_compare.h"
#include "process.h"
#include "run_command.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace vkphong::test {

namespace fs = std::filesystem;

inline const std::string kScenes = VKPHONG_SCENES;
inline const std::vector<std::string> kSize{"--width", "640", "--height", "360"};

inline std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Writes like an editor that saves to a temporary file and renames it over the original.
inline void saveAs(const fs::path& path, const std::string& text) {
    const fs::path temporary = path.string() + ".swp";
    std::ofstream(temporary) << text;
    fs::rename(temporary, path);
}

// Polls the process's stdout until `text` has appeared `count` times (a second reload)
// or `seconds` have passed; true if it did.
inline bool waitForOutputCount(const Process& process, const std::string& text, int count, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
        const std::string out = process.out();
        int found = 0;
        for (std::size_t at = out.find(text); at != std::string::npos; at = out.find(text, at + text.size())) ++found;
        if (found >= count) return true;
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

// build/vkphong, or VKPHONG_TEST_BINARY (an older build, to see a new test fail there).
inline std::string vkphongBinary() {
    const char* other = std::getenv("VKPHONG_TEST_BINARY");
    return other && *other ? other : VKPHONG_BINARY;
}

class Viewer : public ::testing::Test {
protected:
    // One path component: a parameterised test's name ("name/\"robot_arm.json\"") would
    // make a nested folder, and TearDown would remove only the inner one.
    static std::string testName() {
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        for (char& c : name)
            if (c == '/' || c == '"') c = '_';
        return name;
    }
    Xvfb xvfb;
    fs::path dir = fs::temp_directory_path() / ("vkphong-viewer-" + std::to_string(::getpid()) + "-" + testName());
    void SetUp() override { fs::create_directories(dir); }
    void TearDown() override { fs::remove_all(dir); }

    std::vector<std::string> env() const { return {"DISPLAY=" + xvfb.display()}; }
    // xdotool is not ours: without the asan preset's preloads (LeakSanitizer would fail
    // it for libX11's leaks), as Xvfb runs.
    std::vector<std::string> xdotoolEnv() const { return {"DISPLAY=" + xvfb.display(), "LD_PRELOAD="}; }
    // The viewer's window id, focused (xdotool search waits for it); empty on failure.
    std::string focusedViewerWindow() const {
        const RunResult found = runCommand("/usr/bin/xdotool", {"search", "--sync", "--name", "^vkphong"}, xdotoolEnv());
        EXPECT_EQ(found.status, 0) << found.err;
        const std::string window = found.out.substr(0, found.out.find('\n'));
        const RunResult focused = runCommand("/usr/bin/xdotool", {"windowfocus", "--sync", window}, xdotoolEnv());
        EXPECT_EQ(focused.status, 0) << focused.err;
        return found.status == 0 && focused.status == 0 ? window : std::string();
    }
    RunResult vkphong(std::vector<std::string> args) const {
        args.insert(args.end(), kSize.begin(), kSize.end());
        return runCommand(vkphongBinary(), args, env());
    }
    // The same scene captured headlessly, at 640 x 360 unless `size` says otherwise.
    Image capture(const std::string& scene, std::vector<std::string> size = kSize) const {
        const fs::path out = dir / "capture.png";
        std::vector<std::string> args{"capture", scene, "-o", out.string()};
        args.insert(args.end(), size.begin(), size.end());
        const RunResult r = runCommand(VKPHONG_BINARY, args, env());
        EXPECT_EQ(r.status, 0) << r.err;
        return readPng(out.string());
    }
    static void expectClean(const RunResult& r) {
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    }
};

}  // namespace vkphong::test
