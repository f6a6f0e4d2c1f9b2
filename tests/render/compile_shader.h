// Shader compiles for tests that want only the SPIR-V: the product's compile and
// check, with any error thrown.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace vkphong::test {

// glsl::compileGlslFile, throwing glsl::ShaderError with all errors, one per line, if it fails.
std::vector<uint32_t> compileGlslFileOrThrow(const std::filesystem::path& file);

}  // namespace vkphong::test
