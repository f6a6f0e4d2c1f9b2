#include "option_names.h"

namespace vkphong::app {

std::string optionName(capture::Field field) {
    using capture::Field;
    switch (field) {
    case Field::Width: return "--width";
    case Field::Height: return "--height";
    case Field::Assignments: return "--set";
    case Field::Time: return "--time";
    case Field::Shading: return "--shading";
    case Field::Interpolation: return "--interpolation";
    case Field::Term: return "--term";
    case Field::Device: return "--device";
    case Field::Samples: return "--samples";
    case Field::GltfCamera: return "--gltf-camera";
    case Field::Eye: return "--eye";
    case Field::Center: return "--center";
    case Field::Up: return "--up";
    case Field::Fovy: return "--fovy";
    case Field::Ortho: return "--ortho";
    case Field::Output: return "--output";
    case Field::Frames: return "--frames";
    case Field::Fps: return "--fps";
    case Field::Sweeps: return "--sweep";
    case Field::Params: return "--params";
    case Field::Shard: return "--shard";
    case Field::ShardCount: return "--shard-count";
    case Field::Manifest: return "--manifest";
    case Field::Progress: return "--progress";
    case Field::Uniforms: return "--uniform";
    case Field::Textures: return "--texture";
    case Field::Pixel: return "--pixel";
    case Field::Animation: return "--animation";
    case Field::Color: return "--color";
    case Field::OutputDepth: return "--output-depth";
    case Field::OutputIds: return "--output-ids";
    }
    return capture::fieldName(field);
}

void nameOptionsInMessages() { capture::showFieldsAs(optionName); }

}  // namespace vkphong::app
