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

std::optional<std::uint32_t> GltfTextures::texture(int index, const std::string& where, bool srgb) {
    if (index < 0 || std::size_t(index) >= model_.textures.size()) {
        throw std::runtime_error(file_ + ": " + where + ": no texture " + std::to_string(index));
    }
    const tinygltf::Texture& t = model_.textures[std::size_t(index)];
    if (t.source < 0) {  // only an extension's source (KTX2, WebP...)
        if (unusable_.insert(-1 - index).second) {
            warnings_.push_back(file_ + ": " + where + ": textures[" + std::to_string(index) +
                                "] has no image vkphong can read (only PNG and JPEG sources): " + kLeftOff);
        }
        return std::nullopt;
    }
    const auto key = std::make_tuple(t.source, t.sampler, srgb);
    if (const auto found = made_.find(key); found != made_.end()) return found->second;
    std::optional<scene::Texture> decoded = decode(t.source, where);
    if (!decoded) return std::nullopt;
    decoded->srgb = srgb;
    decoded->sampler = samplerFromGltf(t.sampler >= 0 ? &model_.samplers.at(std::size_t(t.sampler)) : nullptr);
    const auto at = static_cast<std::uint32_t>(out_.size());
    out_.push_back(std::move(*decoded));
    made_.emplace(key, at);
    return at;
}

std::optional<scene::Texture> GltfTextures::decode(int source, const std::string& where) {
    if (unusable_.contains(source)) return std::nullopt;
    const tinygltf::Image& image = model_.images.at(std::size_t(source));
    const std::string name = "images[" + std::to_string(source) + "]" + (image.uri.empty() ? "" : " " + image.uri);
    // readGltfFile keeps each image's encoded bytes in `image` (gltf_file.cpp); none when
    // the file could not be read, which it has warned about.
    if (image.image.empty()) {
        unusable_.insert(source);
        return std::nullopt;
    }
    const std::string_view bytes(reinterpret_cast<const char*>(image.image.data()), image.image.size());
    try {
        scene::Texture decoded = decodeTexture(bytes, name);
        decoded.name = file_ + ": " + name;
        return decoded;
    } catch (const TextureLimitError& e) {  // refuses the model, as every limit
        throw std::runtime_error(file_ + ": " + where + ": " + e.what());
    } catch (const std::runtime_error& e) {
        unusable_.insert(source);
        warnings_.push_back(file_ + ": " + where + ": " + e.what() + ": " + kLeftOff);
        return std::nullopt;
    }
}

}  // namespace vkphong::import
