#include "file_reference.h"

#include "import/json_parse.h"

#include <algorithm>
#include <system_error>

namespace vkphong::import {
namespace {

bool hasDriveLetter(const std::string& name) {
    const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    return name.size() >= 2 && letter(name[0]) && name[1] == ':';
}

bool isThere(const std::filesystem::path& path) {
    std::error_code error;
    return std::filesystem::exists(path, error);
}

bool isInside(const std::filesystem::path& folder, const std::filesystem::path& path) {
    const std::filesystem::path relative = path.lexically_normal().lexically_relative(folder.lexically_normal());
    return !relative.empty() && *relative.begin() != ".." && !relative.is_absolute();
}

// What follows the last '\' or '/' (and a drive's ':'), as Windows reads the name.
std::string windowsBaseName(const std::string& name) {
    const std::size_t cut = name.find_last_of(hasDriveLetter(name) ? "\\/:" : "\\/");
    return cut == std::string::npos ? name : name.substr(cut + 1);
}

}  // namespace

FileReference resolveFileReference(const std::filesystem::path& folder, const std::string& name, bool backslashSeparates) {
    FileReference out{folder / name, std::nullopt};
    const bool windows = hasDriveLetter(name) || name.find('\\') != std::string::npos;
    if (!windows) return out;
    // The name as written is looked for only inside the folder, so that whether a file
    // exists outside it never shows (docs/limits.md, "Rendering untrusted files").
    if (isInside(folder, out.path) && isThere(out.path)) return out;
    // "textures\wood.png", ".\wood.png": a relative Windows path, its backslashes separators.
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    const std::filesystem::path relative = folder / std::filesystem::path(slashed).lexically_normal();
    if (backslashSeparates && !hasDriveLetter(name) && isInside(folder, relative) && isThere(relative)) {
        out.path = relative;
        return out;
    }
    const std::string base = windowsBaseName(name);
    if (base.empty() || base == "." || base == ".." || !isThere(folder / base)) return out;
    out.path = folder / base;
    out.warning = inQuotes(name) + ": no such file; using " + out.path.string() +
                  " (the name's base name beside the model)";
    return out;
}

}  // namespace vkphong::import
