// The loader against inputs that would hang it, exhaust memory or mislead: files that
// are not regular or are too large.
#include "scene/loader.h"

#include "scene_json.h"
#include "test_util.h"

#include <cstdlib>
#include <sys/stat.h>

namespace vkphong::scene {
namespace {

using test::loadErrorOf;
using test::withRoot;

// A scene whose first child draws the OBJ at `path` (as written in the file).
std::string drawingObj(const std::string& path) {
    return withRoot(R"({"children": [{"geometry": [{"mesh": {"obj": ")" + path + R"("}, "material": "red"}]}]})");
}

// Sets VKPHONG_MAX_INPUT_BYTES for one test.
class InputLimit {
public:
    explicit InputLimit(const std::string& bytes) { ::setenv("VKPHONG_MAX_INPUT_BYTES", bytes.c_str(), 1); }
    ~InputLimit() { ::unsetenv("VKPHONG_MAX_INPUT_BYTES"); }
    InputLimit(const InputLimit&) = delete;
    InputLimit& operator=(const InputLimit&) = delete;
};

TEST(LoadSceneInputFiles, objThatIsACharacterDeviceIsRefusedWithItsJsonPathBeforeReading) {
    const test::TempDir dir;
    const auto file = dir.write("scene.json", drawingObj("/dev/zero"));
    EXPECT_EQ(loadErrorOf(file),
              file.string() + ": root.children[0].geometry[0].mesh.obj: /dev/zero: not a regular file (a character device)");
}

TEST(LoadSceneInputFiles, objThatIsAFifoIsRefusedWithoutBlocking) {
    const test::TempDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "pipe.obj").c_str(), 0600), 0);
    const auto file = dir.write("scene.json", drawingObj("pipe.obj"));
    EXPECT_EQ(loadErrorOf(file), file.string() + ": root.children[0].geometry[0].mesh.obj: " +
                                     (dir.path() / "pipe.obj").string() + ": not a regular file (a FIFO)");
}

TEST(LoadSceneInputFiles, objThatIsAFolderIsRefused) {
    const test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "meshes.obj");
    const auto file = dir.write("scene.json", drawingObj("meshes.obj"));
    EXPECT_EQ(loadErrorOf(file), file.string() + ": root.children[0].geometry[0].mesh.obj: " +
                                     (dir.path() / "meshes.obj").string() + ": not a regular file (a folder)");
}

TEST(LoadSceneInputFiles, objOverTheInputSizeLimitIsRefusedWithItsJsonPath) {
    const test::TempDir dir;
    const auto obj = dir.write("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + std::string(1000, '#') + "\n");
    const auto file = dir.write("scene.json", drawingObj("big.obj"));
    const InputLimit limit("800");
    EXPECT_EQ(loadErrorOf(file), file.string() + ": root.children[0].geometry[0].mesh.obj: " + obj.string() +
                                     ": 1033 bytes is over the input size limit of 800 bytes "
                                     "(set VKPHONG_MAX_INPUT_BYTES to raise it)");
}

TEST(LoadSceneInputFiles, sceneFileThatIsNotARegularFileIsRefusedBeforeReading) {
    test::expectOnlyRegularFilesRead("pipe.json", loadErrorOf);
}

TEST(LoadSceneInputFiles, sceneFileOverTheInputSizeLimitIsRefused) {
    const test::TempDir dir;
    const std::string json = withRoot("{}");
    const auto file = dir.write("scene.json", json);
    const InputLimit limit(std::to_string(json.size() - 1));
    EXPECT_EQ(loadErrorOf(file), file.string() + ": " + std::to_string(json.size()) +
                                     " bytes is over the input size limit of " + std::to_string(json.size() - 1) +
                                     " bytes (set VKPHONG_MAX_INPUT_BYTES to raise it)");
}

}  // namespace
}  // namespace vkphong::scene
