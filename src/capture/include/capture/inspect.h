// `vkphong inspect SCENE` (docs/cli.md, "inspect"): the traversal without rendering, as
// an indented trace (text), the contract's {"draws": [...]} (json) or the equivalent
// OpenGL 1.x C code (gl). No Vulkan device is made.
#pragma once

#include "capture/render_options.h"

#include "scene/pose.h"
#include "scene/traversal_trace.h"

#include <string>

namespace vkphong::capture {

enum class InspectFormat { Text, Json, Gl };

struct InspectOptions {
    RenderOptions render;  // the scene and its options (--set, --time, --animation)
    InspectFormat format = InspectFormat::Text;
};

// What each format prints for the scene at its pose, `trace` its traversal there.
struct Inspected {
    const scene::Scene& scene;
    const scene::Pose& pose;
    const scene::Trace& trace;
};
std::string inspectText(const Inspected& in);
std::string inspectJson(const Inspected& in);
std::string inspectGl(const Inspected& in);

// Loads the scene as capture does, prints the format on stdout; 0, or throws.
int runInspect(const InspectOptions& options);

// The short text of a float that reads back as the same float ("30", "1.6", "-0.25").
std::string shortestFloat(float x);

}  // namespace vkphong::capture
