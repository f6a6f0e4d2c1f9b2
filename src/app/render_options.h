// The options every rendering command (capture, view) shares, as parsed from the
// command line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::app {

struct RenderOptions {
    std::filesystem::path scene;
    uint32_t width = 1280, height = 720;
    std::vector<std::string> assignments;  // --set NAME=VALUE
    std::string shading = "diffuse";
    std::string interpolation = "phong";  // --interpolation flat|gouraud|phong
    std::string term = "all";             // --term ke|ambient|diffuse|specular
    std::filesystem::path vert, frag;      // custom shaders; empty = built-in
    std::string device;                    // --device NAME substring
    uint32_t samples = 1;
    bool validate = false;                 // --validate (or VKPHONG_VALIDATION)
};

}  // namespace vkphong::app
