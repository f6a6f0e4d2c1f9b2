#include "builtin_variants.h"

#include "render/program_cache.h"

#include "phong.frag.h"
#include "phong.vert.h"
#include "phong_instruments.frag.h"
#include "phong_probe.frag.h"
#include "phong_gouraud.frag.h"
#include "phong_gouraud_fed.frag.h"
#include "phong_gouraud_fed.vert.h"
#include "phong_gouraud_fed_colored.frag.h"
#include "phong_gouraud_fed_colored.vert.h"
#include "phong_gouraud.vert.h"
#include "phong_gouraud_colored.frag.h"
#include "phong_gouraud_colored.vert.h"
#include "phong_gouraud_textured.frag.h"
#include "phong_gouraud_textured.vert.h"
#include "phong_gouraud_textured_colored.frag.h"
#include "phong_gouraud_textured_colored.vert.h"
#include "phong_lit.frag.h"
#include "phong_lit_fed.frag.h"
#include "phong_lit_fed.vert.h"
#include "phong_lit_fed_colored.frag.h"
#include "phong_lit_fed_colored.vert.h"
#include "phong_lit.vert.h"
#include "phong_lit_colored.frag.h"
#include "phong_lit_colored.vert.h"
#include "phong_lit_textured.frag.h"
#include "phong_lit_textured.vert.h"
#include "phong_lit_textured_colored.frag.h"
#include "phong_lit_textured_colored.vert.h"
#include "screen.vert.h"

#include <algorithm>
#include <array>
#include <iterator>

namespace vkphong::render {
namespace {

template <std::size_t N>
bool same(std::span<const uint32_t> words, const uint32_t (&builtin)[N]) {
    return std::ranges::equal(words, builtin);
}

template <std::size_t V, std::size_t F>
ShaderWords pair(const uint32_t (&vertex)[V], const uint32_t (&fragment)[F]) {
    return {vertex, fragment};
}

}  // namespace

ShaderCode builtinShaders() {
    return {{std::begin(phong_vert_spv), std::end(phong_vert_spv)},
            {std::begin(phong_frag_spv), std::end(phong_frag_spv)}};
}

bool isBuiltinPair(std::span<const uint32_t> vertex, std::span<const uint32_t> fragment) {
    return same(vertex, phong_vert_spv) && same(fragment, phong_frag_spv);
}

ShaderWords leanBuiltinPair(bool gouraud, bool textured, bool colored) {
    // By gouraud * 4 + textured * 2 + colored, as shaders/CMakeLists.txt names them.
    static const std::array<ShaderWords, 8> pairs{
        pair(phong_lit_vert_spv, phong_lit_frag_spv),
        pair(phong_lit_colored_vert_spv, phong_lit_colored_frag_spv),
        pair(phong_lit_textured_vert_spv, phong_lit_textured_frag_spv),
        pair(phong_lit_textured_colored_vert_spv, phong_lit_textured_colored_frag_spv),
        pair(phong_gouraud_vert_spv, phong_gouraud_frag_spv),
        pair(phong_gouraud_colored_vert_spv, phong_gouraud_colored_frag_spv),
        pair(phong_gouraud_textured_vert_spv, phong_gouraud_textured_frag_spv),
        pair(phong_gouraud_textured_colored_vert_spv, phong_gouraud_textured_colored_frag_spv)};
    return pairs[(gouraud ? 4 : 0) + (textured ? 2 : 0) + (colored ? 1 : 0)];
}

ShaderWords vertexFedPair(bool gouraud, bool colored) {
    // By gouraud * 2 + colored, as shaders/CMakeLists.txt names them.
    static const std::array<ShaderWords, 4> pairs{
        pair(phong_lit_fed_vert_spv, phong_lit_fed_frag_spv),
        pair(phong_lit_fed_colored_vert_spv, phong_lit_fed_colored_frag_spv),
        pair(phong_gouraud_fed_vert_spv, phong_gouraud_fed_frag_spv),
        pair(phong_gouraud_fed_colored_vert_spv, phong_gouraud_fed_colored_frag_spv)};
    return pairs[(gouraud ? 2 : 0) + (colored ? 1 : 0)];
}

ShaderWords instrumentPair() { return pair(phong_lit_textured_colored_vert_spv, phong_instruments_frag_spv); }

ShaderWords probePair() { return pair(phong_vert_spv, phong_probe_frag_spv); }

std::vector<std::span<const uint32_t>> builtinStages() {
    std::vector<std::span<const uint32_t>> stages{screen_vert_spv};
    for (const ShaderWords pair : {instrumentPair(), probePair()}) stages.insert(stages.end(), {pair.vertex, pair.fragment});
    for (int i = 0; i < 8; ++i) {
        const ShaderWords lean = leanBuiltinPair(i & 4, i & 2, i & 1);
        stages.insert(stages.end(), {lean.vertex, lean.fragment});
    }
    for (int i = 0; i < 4; ++i) {
        const ShaderWords fed = vertexFedPair(i & 2, i & 1);
        stages.insert(stages.end(), {fed.vertex, fed.fragment});
    }
    return stages;
}

}  // namespace vkphong::render
