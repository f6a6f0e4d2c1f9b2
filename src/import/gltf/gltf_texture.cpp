#include "gltf/gltf_texture.h"

#include "import/texture.h"

#include <stdexcept>

namespace vkphong::import {
namespace {

scene::Wrap wrapOf(int mode) {
    if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return scene::Wrap::ClampToEdge;
    if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return scene::Wrap::MirroredRepeat;
    return scene::Wrap::Repeat;
}

}  // namespace

scene::Sampler samplerFromGltf(const tinygltf::Sampler* s) {
    using scene::Filter;
    scene::Sampler out;
    if (!s) return out;
    out.wrapU = wrapOf(s->wrapS);
    out.wrapV = wrapOf(s->wrapT);
    out.mag = s->magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::Nearest : Filter::Linear;
    switch (s->minFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST: out = {out.wrapU, out.wrapV, out.mag, Filter::Nearest, false, Filter::Nearest}; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: out = {out.wrapU, out.wrapV, out.mag, Filter::Linear, false, Filter::Nearest}; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: out.min = Filter::Nearest; out.betweenLevels = Filter::Nearest; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: out.min = Filter::Linear; out.betweenLevels = Filter::Nearest; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: out.min = Filter::Nearest; out.betweenLevels = Filter::Linear; break;
    default: break;  // LINEAR_MIPMAP_LINEAR or undefined
    }
    return out;
}

std::uint32_t GltfTextures::texture(int index, const std::string& where) {
    const auto fail = [&](const std::string& what) { throw std::runtime_error(file_ + ": " + where + ": " + what); };
    if (index < 0 || std::size_t(index) >= model_.textures.size()) fail("no texture " + std::to_string(index));
    const tinygltf::Texture& t = model_.textures[std::size_t(index)];
    if (t.source < 0) fail("textures[" + std::to_string(index) + "] has no image vkphong can read (only PNG and JPEG sources)");
    const auto key = std::make_pair(t.source, t.sampler);
    if (const auto found = made_.find(key); found != made_.end()) return found->second;
    const tinygltf::Image& image = model_.images.at(std::size_t(t.source));
    const std::string name = "images[" + std::to_string(t.source) + "]" + (image.uri.empty() ? "" : " " + image.uri);
    // readGltfFile keeps each image's encoded bytes in `image` (gltf_file.cpp).
    const std::string_view bytes(reinterpret_cast<const char*>(image.image.data()), image.image.size());
    scene::Texture decoded;
    try {
        decoded = decodeTexture(bytes, name);
    } catch (const std::runtime_error& e) {
        fail(e.what());
    }
    decoded.name = file_ + ": " + name;
    decoded.srgb = true;  // baseColorTexture is sRGB-encoded (glTF 2.0, 3.9.2)
    decoded.sampler = samplerFromGltf(t.sampler >= 0 ? &model_.samplers.at(std::size_t(t.sampler)) : nullptr);
    const auto at = static_cast<std::uint32_t>(out_.size());
    out_.push_back(std::move(decoded));
    made_.emplace(key, at);
    return at;
}

}  // namespace vkphong::import
