#include "shader_hash.h"

#include "builtin_variants.h"

#include <span>

namespace vkphong::render {
namespace {

// FNV-1a over 32-bit words: about 0.1 ms for the 400 KB of SPIR-V a renderer may use,
// where SHA-256 of them (with the copy it needs) cost a capture 1-2 ms. A collision
// would only make two sets of shaders share a file: the driver keys its entries itself.
class WordHash {
public:
    void add(uint64_t word) { value_ = (value_ ^ word) * 0x100000001b3ull; }
    // Each stage with its length in front, so no two lists of stages hash the same words.
    void add(std::span<const uint32_t> words) {
        add(uint64_t(words.size()));
        for (const uint32_t w : words) add(uint64_t(w));
    }
    std::string hex() const {
        static constexpr char kHex[] = "0123456789abcdef";
        std::string text(16, '0');
        uint64_t v = value_;
        for (int i = 15; i >= 0; --i, v >>= 4) text[std::size_t(i)] = kHex[v & 15];
        return text;
    }

private:
    uint64_t value_ = 0xcbf29ce484222325ull;
};

}  // namespace

std::string shaderHash(const RendererConfig& config) {
    WordHash hash;
    hash.add(config.shaders.vertex);
    hash.add(config.shaders.fragment);
    hash.add(config.screenShader ? std::span<const uint32_t>(*config.screenShader) : std::span<const uint32_t>());
    for (const std::span<const uint32_t> stage : builtinStages()) hash.add(stage);
    return hash.hex();
}

}  // namespace vkphong::render
