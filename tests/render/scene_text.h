// Small scene files for the probes, written as the contract's JSON so the tests
// exercise the same loader users do. The camera looks at the origin (down -z unless
// `eye` and `up` say otherwise).
#pragma once

#include <string>

namespace vkphong::test {

struct SceneText {
    std::string materials = R"("m": { "ke": [0.05, 0.1, 0.15], "ka": [0.2, 0.3, 0.4], "kd": [0.5, 0.4, 0.3] })";
    std::string ambient = "[0.25, 0.5, 0.75]";
    std::string lights = R"({ "type": "directional", "to_light": [0, 0, 1], "intensity": [0.8, 0.6, 0.4] })";
    std::string background = "[0.11, 0.2, 0.42]";  // away from x.5/255 ties
    std::string eye = "[0, 0, 5]";
    std::string up = "[0, 1, 0]";
    std::string children;  // node objects, comma separated
    std::string parameters;

    std::string json() const {
        return R"({ "format": "vkphong-scene/1",
          "camera": { "eye": )" + eye + R"(, "center": [0, 0, 0], "up": )" + up + R"(,
                      "fovy": 30, "near": 0.1, "far": 100 },
          "background": )" + background + R"(,
          "lighting": { "ambient": )" + ambient + R"(, "lights": [ )" + lights + R"( ] },
          "parameters": { )" + parameters + R"( },
          "materials": { )" + materials + R"( },
          "root": { "name": "root", "children": [ )" + children + R"( ] } })";
    }
};

// A node drawing `mesh` with material `material` under `transform` (a JSON list).
inline std::string node(const std::string& transform, const std::string& mesh = "box",
                        const std::string& material = "m") {
    return R"({ "transform": )" + transform + R"(, "geometry": [ { "mesh": ")" + mesh +
           R"(", "material": ")" + material + R"(" } ] })";
}

}  // namespace vkphong::test
