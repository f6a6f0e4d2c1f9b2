// The pipeline cache on disk through a Renderer (RendererConfig::pipelineCacheFolder):
// the first render writes the file, the next one reads it, and a damaged or truncated
// file, an unwritable folder or other shaders change nothing but whether it is read:
// the pixels are the same every time.
#include "gpu_environment.h"
#include "compile_shader.h"

#include "glsl/glsl_compiler.h"
#include "render/capture.h"
#include "render/frame.h"
#include "scene/pose.h"
#include "scenefile/loader.h"

#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

struct CachedRender {
    std::vector<uint8_t> rgba;
    bool loaded = false;  // the renderer's cache began with the file's data
    bool saved = false;   // and it wrote the file
};

// The robot arm at 48 x 48, its pipelines cached in `folder` (none: no file).
CachedRender renderCached(std::optional<fs::path> folder, const render::ShaderCode& shaders = render::builtinShaders()) {
    const scene::Scene scene = scenefile::loadScene(fs::path(VKPHONG_SCENES) / "robot_arm.json");
    render::RendererConfig config;
    config.extent = {48, 48};
    config.shaders = shaders;
    config.pipelineCacheFolder = std::move(folder);
    render::Renderer renderer(device(), config);
    renderer.setScene(scene);
    render::Capture capture(device());
    const render::PreparedFrame frame = render::prepareFrame(scene, scene::filePose(scene), 1.0f, {});
    capture.render(renderer, frame.draws, frame.uniforms);
    CachedRender out;
    out.loaded = renderer.pipelineCacheLoaded();
    out.saved = renderer.savePipelineCache();
    const std::span<const uint8_t> rgba = capture.readback(renderer);
    out.rgba.assign(rgba.begin(), rgba.end());
    return out;
}

std::vector<fs::path> filesIn(const fs::path& folder) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) files.push_back(entry.path());
    return files;
}

std::string bytesOf(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

void writeBytes(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

class PipelineCacheTest : public TempDirTest {
protected:
    fs::path folder = dir / "vkphong";
    std::vector<uint8_t> uncached = renderCached(std::nullopt).rgba;
};

TEST_F(PipelineCacheTest, theFirstRenderWritesTheFileAndTheSecondReadsIt) {
    const CachedRender first = renderCached(folder);
    EXPECT_FALSE(first.loaded);
    EXPECT_TRUE(first.saved);
    const std::vector<fs::path> files = filesIn(folder);
    ASSERT_EQ(files.size(), 1u) << "one file, and no temporary one left";
    EXPECT_EQ(files[0].filename().string().rfind("pipelines-", 0), 0u) << files[0];
    const CachedRender second = renderCached(folder);
    EXPECT_TRUE(second.loaded);
    EXPECT_EQ(first.rgba, uncached);
    EXPECT_EQ(second.rgba, uncached);
}

TEST_F(PipelineCacheTest, aDamagedOrTruncatedFileIsIgnoredAndWrittenAgain) {
    renderCached(folder);
    const fs::path file = filesIn(folder).at(0);
    const std::string whole = bytesOf(file);
    std::string flipped = whole;
    flipped.back() = char(flipped.back() ^ 0x40);
    for (const std::string& damaged : {flipped, whole.substr(0, whole.size() - 1), whole.substr(0, 10), std::string()}) {
        writeBytes(file, damaged);
        const CachedRender render = renderCached(folder);
        EXPECT_FALSE(render.loaded) << damaged.size() << " bytes";
        EXPECT_TRUE(render.saved) << damaged.size() << " bytes";
        EXPECT_EQ(render.rgba, uncached) << damaged.size() << " bytes";
        EXPECT_EQ(bytesOf(file), whole) << "written whole again";
    }
}

TEST_F(PipelineCacheTest, aFolderThatCannotBeMadeIsIgnored) {
    // A file where the folder would be. (A folder's mode would not do: tests may run as
    // root, who writes anywhere.)
    writeBytes(folder, "not a folder");
    for (const fs::path& where : {folder, folder / "below"}) {
        const CachedRender render = renderCached(where);
        EXPECT_FALSE(render.loaded) << where;
        EXPECT_FALSE(render.saved) << where;
        EXPECT_EQ(render.rgba, uncached) << where;
    }
    EXPECT_EQ(bytesOf(folder), "not a folder");
}

TEST_F(PipelineCacheTest, aFifoInPlaceOfTheFileIsNeitherReadNorWritten) {
    renderCached(folder);
    const fs::path file = filesIn(folder).at(0);
    fs::remove(file);
    ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);
    const CachedRender render = renderCached(folder);  // would hang if it opened the FIFO to read or write
    EXPECT_FALSE(render.loaded);
    EXPECT_FALSE(render.saved);
    EXPECT_EQ(render.rgba, uncached);
}

TEST_F(PipelineCacheTest, otherShadersGetAnotherFile) {
    renderCached(folder);
    const render::ShaderCode templates{render::builtinShaders().vertex,
                                       compileGlslFileOrThrow(glsl::builtinShaderDir() / "template.frag")};
    const CachedRender custom = renderCached(folder, templates);
    EXPECT_FALSE(custom.loaded) << "the built-in shaders' file is not theirs";
    EXPECT_TRUE(custom.saved);
    ASSERT_EQ(filesIn(folder).size(), 2u);
    EXPECT_TRUE(renderCached(folder, templates).loaded);
    EXPECT_TRUE(renderCached(folder).loaded) << "and the built-in shaders' file is still theirs";
}

}  // namespace
}  // namespace vkphong::test
