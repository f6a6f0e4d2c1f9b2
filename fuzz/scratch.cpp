#include "scratch.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace vkphong::fuzz {
namespace {

// Never destroyed: the clean-up at exit reads it, and a function-local static would be
// destroyed before a handler registered while it was being constructed.
const std::filesystem::path* scratch = nullptr;

void removeScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(*scratch, ignored);
}

std::filesystem::path makeScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/vkphong-fuzz-XXXXXX";
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("fuzz: cannot make " + pattern);
    // Read by io::inputSizeLimit() at each read: a buffer or image a glTF names may be
    // any file on the machine, and none should cost more than this.
    ::setenv("VKPHONG_MAX_INPUT_BYTES", "1048576", 1);
    return pattern;
}

}  // namespace

const std::filesystem::path& scratchDir() {
    // libFuzzer runs inputs one at a time, on one thread.
    if (!scratch) {
        scratch = new std::filesystem::path(makeScratchDir());
        std::atexit(&removeScratchDir);
    }
    return *scratch;
}

std::filesystem::path writeScratch(std::string_view name, const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path path = scratchDir() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out.flush()) throw std::runtime_error("fuzz: cannot write " + path.string());
    return path;
}

void removeScratch(std::string_view name) {
    std::error_code ignored;
    std::filesystem::remove(scratchDir() / name, ignored);
}

scene::ImportBudget smallBudget() {
    scene::ImportBudget budget;
    budget.limits.nodes = 2'000;
    budget.limits.geometry = 2'000;
    budget.limits.meshTriangles = 20'000;
    budget.limits.sceneTriangles = 50'000;
    return budget;
}

}  // namespace vkphong::fuzz
