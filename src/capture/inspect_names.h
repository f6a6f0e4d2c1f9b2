// What inspect's three formats share: how an operation and its arguments are written.
#pragma once

#include "capture/inspect.h"

#include <string>

namespace vkphong::capture {

// "translate", "rotate", "scale", "matrix", "quaternion": the scene format's words.
const char* opName(scene::TransformOp::Kind kind);

// An argument as text shows it: "30", or "theta=30" where it reads a parameter
// ("-theta=-30" where it reads it negated).
std::string argumentText(const scene::Scene& scene, const scene::TraceArgument& argument);

// "theta=30 phi=30 ...": the pose's values of every parameter, in file order.
std::string parameterList(const scene::Scene& scene, const scene::Pose& pose);

}  // namespace vkphong::capture
