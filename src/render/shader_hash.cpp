#include "shader_hash.h"

#include "builtin_variants.h"

#include "io/sha256.h"

#include <span>

namespace vkphong::render {
namespace {

// Each stage with its length in front, so no two lists of stages make the same bytes.
void append(std::string& bytes, std::span<const uint32_t> words) {
    const uint64_t count = words.size();
    bytes.append(reinterpret_cast<const char*>(&count), sizeof count);
    bytes.append(reinterpret_cast<const char*>(words.data()), words.size_bytes());
}

}  // namespace

std::string shaderHash(const RendererConfig& config) {
    std::string bytes;
    append(bytes, config.shaders.vertex);
    append(bytes, config.shaders.fragment);
    append(bytes, config.screenShader ? std::span<const uint32_t>(*config.screenShader) : std::span<const uint32_t>());
    for (const std::span<const uint32_t> stage : builtinStages()) append(bytes, stage);
    return io::sha256Hex(bytes);
}

}  // namespace vkphong::render
