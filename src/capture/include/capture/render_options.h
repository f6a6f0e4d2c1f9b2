// The options every rendering command (capture, view) shares, as parsed from the
// command line, and their shading words turned into the renderer's enums.
#pragma once

#include "render/shading.h"
#include "scene/scene.h"

#include <cstdint>
#include <optional>
#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::capture {

struct RenderOptions {
    std::filesystem::path scene;  // empty: no scene, --frag drawn over the whole image
    uint32_t width = 1280, height = 720;
    std::vector<std::string> assignments;  // --set NAME=VALUE
    std::string shading = "diffuse";
    std::string interpolation = "phong";  // --interpolation flat|gouraud|phong
    std::string term = "all";             // --term ke|ambient|diffuse|specular
    std::filesystem::path vert, frag;      // custom shaders; empty = built-in
    std::filesystem::path post;            // --post P.frag: a full-screen pass over the lit image
    std::vector<std::string> uniforms;     // --uniform NAME=VALUE: a Params member of the shaders
    std::vector<std::string> textures;     // --texture NAME=FILE.png[:srgb]: a sampler2D of the shaders
    std::string device;                    // --device NAME: whole words or an index
    uint32_t samples = 1;
    bool validate = false;                 // --validate (or VKPHONG_VALIDATION)
    std::string eye, center, up;           // camera overrides, "X,Y,Z"; empty = the scene's
    std::optional<float> fovy;
    std::optional<float> ortho;            // --ortho HEIGHT: orthographic, the view that many units high
    bool fit = false;                      // --fit: framed from the camera's direction after the overrides
    std::optional<uint32_t> gltfCamera;    // --gltf-camera N: the model's camera N, before the overrides
    float time = 0.0f;                     // --time T: the animation's clock, seconds
    std::optional<uint32_t> animation;     // --animation N: which of the model's glTF animations plays
    std::string color;                     // --color linear|srgb; empty: the scene's (a model file's srgb)
};

// --shading MODE; throws UsageError naming the modes for an unknown one.
render::ShadingMode shadingModeOption(const std::string& name);
// --interpolation MODE and --term TERM, likewise.
render::Interpolation interpolationOption(const std::string& name);
render::Term termOption(const std::string& name);
// All three from the options.
render::ShadingOptions shadingFromOptions(const RenderOptions& options);
// The colour encoding: --color when given (UsageError naming the two for another
// word), else the scene's (`scene` null: no scene, the --frag shader alone: linear).
scene::ColorEncoding colorEncodingOption(const RenderOptions& options, const scene::Scene* scene);


}  // namespace vkphong::capture
