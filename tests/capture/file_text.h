// A file's bytes as a string, for the capture tests' exact comparisons.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

namespace vkphong::test {

inline std::string fileText(const std::filesystem::path& path) {
    std::string text;
    if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
        char buffer[4096];
        for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
        std::fclose(file);
    }
    return text;
}

}  // namespace vkphong::test
