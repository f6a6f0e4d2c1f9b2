// A model that makes vkphong read every kind of input it has, written into a test's
// folder: a scene that imports a glTF (an external .bin buffer and .png image) and an OBJ
// (its .mtl naming a texture), a custom fragment shader that includes a file
// beside it, a --params file and a --ref PNG. For the tests that point each output of a
// command at each of its inputs (tests/cli/own_input_test.cpp, tests/viewer).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vkphong::test {

struct EveryInput {
    std::filesystem::path scene, gltf, buffer, image, obj, mtl, mtlImage, frag, include, params, ref;

    // The files a capture of `scene` with `frag` (and, unless a batch, `ref`) reads.
    std::vector<std::filesystem::path> renderInputs(bool withRef) const {
        std::vector<std::filesystem::path> all{scene, gltf, buffer, image, obj, mtl, mtlImage, frag, include};
        if (withRef) all.push_back(ref);
        return all;
    }
};

// A 2 x 2 RGBA PNG (tests/data/obj/mtl/checker.png): the texture, and a 2 x 2 --ref.
inline const std::string kTinyPng(
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x02\x00\x00\x00\x02\x08\x06"
    "\x00\x00\x00\x72\xb6\x0d\x24\x00\x00\x00\x13\x49\x44\x41\x54\x78\xda\x63\xf8\xcf\xc0\xf0\x1f\x0c\x81\x34"
    "\x08\x34\x00\x00\x49\x49\x09\x78\x9c\x51\x17\x92\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
    76);

// One triangle: positions, then texture coordinates, as little-endian floats.
inline std::string triangleBuffer() {
    const float values[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1};
    return std::string(reinterpret_cast<const char*>(values), sizeof values);
}

inline const char* kTriangleGltf = R"({
  "asset": {"version": "2.0"},
  "buffers": [{"uri": "model.bin", "byteLength": 60}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
  "images": [{"uri": "texture.png"}],
  "textures": [{"source": 0}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
  "nodes": [{"mesh": 0}],
  "scenes": [{"nodes": [0]}],
  "scene": 0
})";

inline const char* kEveryInputScene = R"({
  "format": "vkphong-scene/1",
  "camera": {"eye": [0, 0, 4], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 40, "near": 0.1, "far": 100},
  "lighting": {"ambient": [0.2, 0.2, 0.2],
               "lights": [{"type": "directional", "to_light": [0, 0, 1], "intensity": [1, 1, 1]}]},
  "parameters": {"theta": {"value": 0, "min": -180, "max": 180}},
  "root": {"children": [{"import": "model.gltf"}, {"import": "textured.obj"}]}
})";

inline void writeFile(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

inline std::string fileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

// Writes the model into `dir`; `shaders` is vkphong's shader folder, whose phong.frag
// and lighting.glsl become the custom shader and the include found beside it.
inline EveryInput writeEveryInput(const std::filesystem::path& dir, const std::filesystem::path& shaders) {
    namespace fs = std::filesystem;
    fs::create_directories(dir / "mtl");
    EveryInput in{dir / "scene.json", dir / "model.gltf", dir / "model.bin", dir / "texture.png",
                  dir / "textured.obj", dir / "mtl" / "textured.mtl", dir / "mtl" / "checker.png",
                  dir / "custom.frag", dir / "lighting.glsl", dir / "params.jsonl", dir / "ref.png"};
    writeFile(in.scene, kEveryInputScene);
    writeFile(in.gltf, kTriangleGltf);
    writeFile(in.buffer, triangleBuffer());
    writeFile(in.image, kTinyPng);
    writeFile(in.obj, "mtllib mtl/textured.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                      "usemtl checker\nf 1/1 2/2 3/3\n");
    writeFile(in.mtl, "newmtl checker\nKd 1 1 1\nmap_Kd checker.png\n");
    writeFile(in.mtlImage, kTinyPng);
    fs::copy_file(shaders / "phong.frag", in.frag);
    fs::copy_file(shaders / "lighting.glsl", in.include);
    writeFile(in.params, "{\"theta\": 10}\n");
    writeFile(in.ref, kTinyPng);
    return in;
}

}  // namespace vkphong::test
