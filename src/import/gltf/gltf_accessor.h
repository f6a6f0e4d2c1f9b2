// glTF accessors read into vkphong's types (internal to the scene library): every
// component type the specification and KHR_mesh_quantization allow for positions,
// normals and indices, normalized integers, byteStride and sparse accessors, with every
// byte range checked against its buffer view and buffer.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace vkphong::import {

// What an accessor is read as, and which component types that allows.
enum class AccessorUse { Position, Normal, Index, TexCoord, Color, Tangent, Keyframes };

// Reads one model's accessors. Messages: "FILE: USE: accessors[N]: what", where USE is
// the JSON path that names the accessor ("meshes[0].primitives[1].attributes.NORMAL").
class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, std::string file) : model_(model), file_(std::move(file)) {}

    // A VEC3 position or normal accessor's elements, normalized integers mapped to
    // [-1, 1] or [0, 1] as the specification says, sparse values substituted.
    std::vector<glm::vec3> vec3(int accessor, AccessorUse use, const std::string& where) const;

    // A TEXCOORD_n accessor (VEC2) as (u, v).
    std::vector<glm::vec2> vec2(int accessor, const std::string& where) const;

    // A COLOR_n accessor (VEC3 or VEC4) as linear RGBA in [0, 1]; a VEC3's alpha is 1.
    std::vector<glm::vec4> color(int accessor, const std::string& where) const;

    // A TANGENT accessor (VEC4: xyz the tangent, w the bitangent's sign), normalized
    // integers as KHR_mesh_quantization allows; a non-finite one becomes 0 (none).
    std::vector<glm::vec4> tangent(int accessor, const std::string& where) const;

    // A SCALAR index accessor (unsigned byte, short or int).
    std::vector<std::uint32_t> indices(int accessor, const std::string& where) const;

    // An animation sampler's input (SCALAR times, `components` 1) or output (VEC3 of
    // translations or scales: 3; VEC4 rotations: 4; FLOAT, or normalized integers for
    // rotations as KHR_mesh_quantization allows), the components of all elements in order.
    std::vector<float> keyframes(int accessor, int components, const std::string& where) const;

    // The accessor's element count, unread (for the triangle limits).
    std::size_t count(int accessor) const { return model_.accessors.at(std::size_t(accessor)).count; }

    const std::string& file() const { return file_; }

private:
    struct Bytes;
    Bytes view(int bufferView, const std::string& where) const;
    // Calls begin() once the elements are known to fit (so nothing is allocated for an
    // accessor that lies about its count), then put(element, component, value) for each.
    template <typename Begin, typename Put>
    void read(int index, int components, const std::string& where, Begin begin, Put put) const;
    template <typename Put>
    void readSparse(const tinygltf::Accessor& a, int components, const std::string& where, Put put) const;
    // A VEC2, VEC3 or VEC4 accessor of a kind `use` allows, read as floats.
    template <int N>
    std::vector<glm::vec<N, float>> floats(int accessor, AccessorUse use, const std::string& where) const;
    // The type and component type `use` allows, and a count within reach of the limits.
    void checkKind(const tinygltf::Accessor& a, AccessorUse use, const std::string& where) const;

    const tinygltf::Model& model_;
    std::string file_;
};

}  // namespace vkphong::import
