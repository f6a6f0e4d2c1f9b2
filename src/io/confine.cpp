#include "io/confine.h"

#include "io/input_file.h"

#include <algorithm>
#include <vector>

namespace vkphong::io {
namespace fs = std::filesystem;
namespace {

struct Fence {
    fs::path folder;                // canonical; empty: unconfined
    std::vector<fs::path> allowed;  // canonical folders read beyond it
};

Fence& fence() {
    static Fence instance;
    return instance;
}

bool isInside(const fs::path& file, const fs::path& folder) {
    return std::mismatch(folder.begin(), folder.end(), file.begin(), file.end()).first == folder.end();
}

}  // namespace

void confineInputs(const fs::path& folder) {
    fence().folder.clear();
    if (folder.empty()) return;
    std::error_code ec;
    const fs::path canonical = fs::canonical(folder, ec);
    if (ec || !fs::is_directory(canonical, ec))
        throw InputFileError(folder.string() + ": the confine folder is not a folder" +
                             (ec ? " (" + ec.message() + ")" : std::string()));
    fence().folder = canonical;
}

void allowBeyondConfine(const fs::path& folder) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(folder, ec);
    if (!ec) fence().allowed.push_back(canonical);
}

bool inputsConfined() { return !fence().folder.empty(); }

fs::path confinedPath(const fs::path& path) {
    const Fence& f = fence();
    if (f.folder.empty()) return path;
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(path, ec);
    if (ec) throw InputFileError(path.string() + ": " + ec.message());
    const auto inside = [&resolved](const fs::path& folder) { return isInside(resolved, folder); };
    if (inside(f.folder) || std::any_of(f.allowed.begin(), f.allowed.end(), inside)) return resolved;
    throw InputFileError(path.string() + ": outside the confine folder " + f.folder.string() + " (--confine); not read");
}

}  // namespace vkphong::io
