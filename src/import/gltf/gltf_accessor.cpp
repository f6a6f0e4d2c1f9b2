#include "gltf/gltf_accessor.h"

#include "scene/limits.h"
#include "scene/mesh.h"

#include "io/huge_pages.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace vkphong::import {
namespace {

// More elements than the triangle limit could ever use are refused before anything
// is allocated for them (an accessor without a buffer view costs no bytes in the file).
constexpr std::size_t kMaxElements = 3 * scene::kMaxObjTriangles;

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE, kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
              kShort = TINYGLTF_COMPONENT_TYPE_SHORT, kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
              kUInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

std::size_t componentSize(int type) {
    if (type == kByte || type == kUByte) return 1;
    if (type == kShort || type == kUShort) return 2;
    return 4;
}

std::string componentName(int type) {
    switch (type) {
    case kByte: return "BYTE";
    case kUByte: return "UNSIGNED_BYTE";
    case kShort: return "SHORT";
    case kUShort: return "UNSIGNED_SHORT";
    case kUInt: return "UNSIGNED_INT";
    case kFloat: return "FLOAT";
    default: return std::to_string(type);
    }
}

std::string typeName(int type) {
    if (type == TINYGLTF_TYPE_SCALAR) return "SCALAR";
    if (type >= TINYGLTF_TYPE_VEC2 && type <= TINYGLTF_TYPE_VEC4) return "VEC" + std::to_string(type);
    return "MAT" + std::to_string(type - 32);
}

// `out` as `n` zeros, its memory advised huge pages first (a large model's attributes
// are megabytes each).
template <typename T>
void zeros(std::vector<T>& out, std::size_t n) {
    out.reserve(n);
    io::adviseHugePages(out);
    out.assign(n, T(0));
}

template <typename T>
T load(const unsigned char* p) {
    T value;
    std::memcpy(&value, p, sizeof value);  // glTF data need not be aligned for us
    return value;
}

// One component as the specification reads it; normalized integers map to [-1, 1]
// (signed, -128 and -32768 clamped to -1) or [0, 1] (unsigned).
double component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
    case kByte: return normalized ? std::max(load<std::int8_t>(p) / 127.0, -1.0) : load<std::int8_t>(p);
    case kUByte: return normalized ? load<std::uint8_t>(p) / 255.0 : load<std::uint8_t>(p);
    case kShort: return normalized ? std::max(load<std::int16_t>(p) / 32767.0, -1.0) : load<std::int16_t>(p);
    case kUShort: return normalized ? load<std::uint16_t>(p) / 65535.0 : load<std::uint16_t>(p);
    case kUInt: return normalized ? load<std::uint32_t>(p) / 4294967295.0 : load<std::uint32_t>(p);
    default: return load<float>(p);
    }
}

// Whether `bytes` from `offset` hold `count` elements of `size` bytes `stride` apart.
bool fits(std::size_t bytes, std::size_t offset, std::size_t count, std::size_t stride, std::size_t size) {
    if (offset > bytes || size > bytes - offset) return false;
    return count <= 1 || (count - 1) <= (bytes - offset - size) / stride;
}

}  // namespace

struct AccessorReader::Bytes {
    const unsigned char* data;
    std::size_t size;
    std::size_t stride;  // 0: tightly packed
};

AccessorReader::Bytes AccessorReader::view(int index, const std::string& where) const {
    const tinygltf::BufferView& v = model_.bufferViews.at(std::size_t(index));
    const tinygltf::Buffer& b = model_.buffers.at(std::size_t(v.buffer));
    if (!fits(b.data.size(), v.byteOffset, 1, 1, v.byteLength)) {
        throw std::runtime_error(file_ + ": " + where + ": bufferViews[" + std::to_string(index) + "]: bytes " +
                                 std::to_string(v.byteOffset) + ".." + std::to_string(v.byteOffset + v.byteLength) +
                                 " run past the end of buffers[" + std::to_string(v.buffer) + "] (" +
                                 std::to_string(b.data.size()) + " bytes)");
    }
    return {b.data.data() + v.byteOffset, v.byteLength, v.byteStride};
}

template <typename Begin, typename Put>
void AccessorReader::read(int index, int components, const std::string& where, Begin begin, Put put) const {
    const tinygltf::Accessor& a = model_.accessors.at(std::size_t(index));
    const std::string at = where + ": accessors[" + std::to_string(index) + "]";
    const auto fail = [&](const std::string& what) { throw std::runtime_error(file_ + ": " + at + ": " + what); };
    const std::size_t csize = componentSize(a.componentType), size = csize * std::size_t(components);
    if (a.bufferView >= 0) {
        const Bytes bytes = view(a.bufferView, at);
        const std::size_t stride = bytes.stride ? bytes.stride : size;
        if (stride < size) fail("byteStride " + std::to_string(stride) + " is less than an element's " + std::to_string(size) + " bytes");
        if (!fits(bytes.size, a.byteOffset, a.count, stride, size)) {
            fail(std::to_string(a.count) + " elements from byte " + std::to_string(a.byteOffset) + ", " +
                 std::to_string(stride) + " apart, run past the end of bufferViews[" + std::to_string(a.bufferView) +
                 "] (" + std::to_string(bytes.size) + " bytes)");
        }
        begin();
        const unsigned char* first = bytes.data + a.byteOffset;
        const auto each = [&](auto decode) {
            for (std::size_t i = 0; i < a.count; ++i) {
                for (int c = 0; c < components; ++c) put(i, c, decode(first + i * stride + std::size_t(c) * csize));
            }
        };
        // Floats and 32-bit indices, the common cases, without component()'s switch per value.
        if (a.componentType == kFloat) {
            each([](const unsigned char* p) { return double(load<float>(p)); });
        } else if (a.componentType == kUInt && !a.normalized) {
            each([](const unsigned char* p) { return double(load<std::uint32_t>(p)); });
        } else {
            each([&a](const unsigned char* p) { return component(p, a.componentType, a.normalized); });
        }
    } else {
        begin();  // without a buffer view the elements are zeros, which the output starts as
    }
    if (a.sparse.isSparse) readSparse(a, components, at, put);
}

template <typename Put>
void AccessorReader::readSparse(const tinygltf::Accessor& a, int components, const std::string& at, Put put) const {
    const auto fail = [&](const std::string& what) { throw std::runtime_error(file_ + ": " + at + ".sparse: " + what); };
    const auto count = std::size_t(a.sparse.count);
    if (count > a.count) fail(std::to_string(count) + " sparse values for " + std::to_string(a.count) + " elements");
    const int indexType = a.sparse.indices.componentType;
    const std::size_t csize = componentSize(a.componentType), size = csize * std::size_t(components);
    const Bytes indices = view(a.sparse.indices.bufferView, at + ".sparse.indices");
    const Bytes values = view(a.sparse.values.bufferView, at + ".sparse.values");
    const auto indexOffset = std::size_t(a.sparse.indices.byteOffset), valueOffset = std::size_t(a.sparse.values.byteOffset);
    if (!fits(indices.size, indexOffset, count, componentSize(indexType), componentSize(indexType))) {
        fail("indices: " + std::to_string(count) + " indices run past the end of their buffer view");
    }
    if (!fits(values.size, valueOffset, count, size, size)) {
        fail("values: " + std::to_string(count) + " values run past the end of their buffer view");
    }
    for (std::size_t k = 0; k < count; ++k) {
        const auto target = std::size_t(component(indices.data + indexOffset + k * componentSize(indexType), indexType, false));
        if (target >= a.count) {  // not the value read: a buffer may be any file's bytes
            fail("indices: element " + std::to_string(k) + ": index out of range (" + std::to_string(a.count) + " elements)");
        }
        const unsigned char* element = values.data + valueOffset + k * size;
        for (int c = 0; c < components; ++c) put(target, c, component(element + std::size_t(c) * csize, a.componentType, a.normalized));
    }
}

void AccessorReader::checkKind(const tinygltf::Accessor& a, AccessorUse use, const std::string& where) const {
    const int t = a.componentType;
    bool ok = false;
    std::string wanted;
    switch (use) {
    case AccessorUse::Position:
        ok = a.type == TINYGLTF_TYPE_VEC3 && t != kUInt && (t != kFloat || !a.normalized);
        wanted = "a POSITION accessor must be VEC3 of FLOAT, or of (normalized) BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT";
        break;
    case AccessorUse::Normal:
        ok = a.type == TINYGLTF_TYPE_VEC3 && (t == kFloat ? !a.normalized : (t == kByte || t == kShort) && a.normalized);
        wanted = "a NORMAL accessor must be VEC3 of FLOAT, normalized BYTE or normalized SHORT";
        break;
    case AccessorUse::TexCoord:  // KHR_mesh_quantization adds the (normalized) integers
        ok = a.type == TINYGLTF_TYPE_VEC2 && t != kUInt && (t != kFloat || !a.normalized);
        wanted = "a TEXCOORD accessor must be VEC2 of FLOAT, or of (normalized) BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT";
        break;
    case AccessorUse::Color:
        ok = (a.type == TINYGLTF_TYPE_VEC3 || a.type == TINYGLTF_TYPE_VEC4) &&
             (t == kFloat ? !a.normalized : (t == kUByte || t == kUShort) && a.normalized);
        wanted = "a COLOR accessor must be VEC3 or VEC4 of FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
        break;
    case AccessorUse::Keyframes:  // the type is the caller's (keyframes() checks it)
        ok = t == kFloat ? !a.normalized : a.normalized && t != kUInt;
        wanted = "an animation accessor must be of FLOAT, or of normalized BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT";
        break;
    case AccessorUse::Tangent:
        ok = a.type == TINYGLTF_TYPE_VEC4 && (t == kFloat ? !a.normalized : (t == kByte || t == kShort) && a.normalized);
        wanted = "a TANGENT accessor must be VEC4 of FLOAT, normalized BYTE or normalized SHORT";
        break;
    case AccessorUse::Index:
        ok = a.type == TINYGLTF_TYPE_SCALAR && (t == kUByte || t == kUShort || t == kUInt) && !a.normalized;
        wanted = "an index accessor must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT";
        break;
    }
    if (a.count > kMaxElements) {
        throw std::runtime_error(file_ + ": " + where + ": " + std::to_string(a.count) +
                                 " elements are more than vkphong reads (" + std::to_string(kMaxElements) + ")");
    }
    if (ok) return;
    const std::string got = typeName(a.type) + " of " + (a.normalized ? "normalized " : "") + componentName(t);
    throw std::runtime_error(file_ + ": " + where + ": " + wanted + ", got " + got);
}

template <int N>
std::vector<glm::vec<N, float>> AccessorReader::floats(int accessor, AccessorUse use, const std::string& where) const {
    const tinygltf::Accessor& a = model_.accessors.at(std::size_t(accessor));
    checkKind(a, use, where + ": accessors[" + std::to_string(accessor) + "]");
    std::vector<glm::vec<N, float>> out;
    read(accessor, N, where, [&] { zeros(out, a.count); },
         [&](std::size_t i, int c, double v) { out[i][c] = static_cast<float>(v); });
    return out;
}

namespace {

template <int N>
bool finite(const glm::vec<N, float>& v) {
    for (int c = 0; c < N; ++c) {
        if (!std::isfinite(v[c])) return false;
    }
    return true;
}

}  // namespace

std::vector<glm::vec3> AccessorReader::vec3(int accessor, AccessorUse use, const std::string& where) const {
    std::vector<glm::vec3> out = floats<3>(accessor, use, where);
    if (use != AccessorUse::Position) return out;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!finite(out[i])) {
            throw std::runtime_error(file_ + ": " + where + ": accessors[" + std::to_string(accessor) + "]: position " +
                                     std::to_string(i) + " is not finite");
        }
    }
    return out;
}

std::vector<glm::vec2> AccessorReader::vec2(int accessor, const std::string& where) const {
    std::vector<glm::vec2> out = floats<2>(accessor, AccessorUse::TexCoord, where);
    for (glm::vec2& uv : out) {
        if (!finite(uv)) uv = glm::vec2(0.0f);  // a texel, not a crash
    }
    return out;
}

std::vector<glm::vec4> AccessorReader::color(int accessor, const std::string& where) const {
    const tinygltf::Accessor& a = model_.accessors.at(std::size_t(accessor));
    checkKind(a, AccessorUse::Color, where + ": accessors[" + std::to_string(accessor) + "]");
    const int components = a.type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
    std::vector<glm::vec4> out;
    const glm::vec4 none(0.0f, 0.0f, 0.0f, components == 4 ? 0.0f : 1.0f);  // a VEC3's alpha is 1
    read(accessor, components, where, [&] { out.assign(a.count, none); }, [&](std::size_t i, int c, double v) {
        out[i][c] = std::isfinite(v) ? std::clamp(static_cast<float>(v), 0.0f, 1.0f) : 0.0f;
    });
    return out;
}

std::vector<glm::vec4> AccessorReader::tangent(int accessor, const std::string& where) const {
    std::vector<glm::vec4> out = floats<4>(accessor, AccessorUse::Tangent, where);
    for (glm::vec4& t : out) {
        if (!finite(t)) t = glm::vec4(0.0f);  // no tangent: the renderer derives one
    }
    return out;
}

std::vector<float> AccessorReader::keyframes(int accessor, int components, const std::string& where) const {
    const tinygltf::Accessor& a = model_.accessors.at(std::size_t(accessor));
    const std::string at = where + ": accessors[" + std::to_string(accessor) + "]";
    const int type = components == 1 ? TINYGLTF_TYPE_SCALAR : components;  // TINYGLTF_TYPE_VECn is n
    if (a.type != type) {
        throw std::runtime_error(file_ + ": " + at + ": expected " + typeName(type) + ", got " + typeName(a.type));
    }
    checkKind(a, AccessorUse::Keyframes, at);
    std::vector<float> out;
    const auto n = std::size_t(components);
    read(accessor, components, where, [&] { zeros(out, a.count * n); },
         [&](std::size_t i, int c, double v) { out[i * n + std::size_t(c)] = static_cast<float>(v); });
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!std::isfinite(out[i])) {
            throw std::runtime_error(file_ + ": " + at + ": element " + std::to_string(i / n) + " is not finite");
        }
    }
    return out;
}

std::vector<std::uint32_t> AccessorReader::indices(int accessor, const std::string& where) const {
    const tinygltf::Accessor& a = model_.accessors.at(std::size_t(accessor));
    checkKind(a, AccessorUse::Index, where + ": accessors[" + std::to_string(accessor) + "]");
    std::vector<std::uint32_t> out;
    read(accessor, 1, where, [&] { zeros(out, a.count); },
         [&](std::size_t i, int, double v) { out[i] = static_cast<std::uint32_t>(v); });
    return out;
}

}  // namespace vkphong::import
