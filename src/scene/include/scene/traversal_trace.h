// The traversal as a list of events, for `vkphong inspect` (docs/cli.md, "inspect"): the
// walk scene::traverse makes (same order, the same apply() on the same stack, so the
// same matrices), with each push, operation, draw and pop written down instead of only
// the draws. A geometry's own transform is pushed and popped around it; a geometry
// without one is drawn on its node's matrix with no push, as a GL program would.
#pragma once

#include "scene/scene.h"
#include "scene/traverse.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <vector>

namespace vkphong::scene {

// One argument of an operation: its value as applied, and the parameter it reads
// (index into Scene::parameters; `negate` when written "-name"), if it reads one.
struct TraceArgument {
    float value = 0.0f;
    std::optional<std::uint32_t> parameter;
    bool negate = false;
};

// An operation with its arguments resolved: translate, scale x y z; rotate angle
// (degrees), x y z; quaternion x y z w; matrix its 16 numbers, column-major.
struct TraceOp {
    TransformOp::Kind kind = TransformOp::Kind::Translate;
    std::vector<TraceArgument> arguments;
    glm::mat4 matrix{1.0f};  // what it multiplies the top by, on the right
};

struct TraceEvent {
    // EnterNode and LeaveNode bracket a node's events (its Push to its Pop).
    enum class Kind { EnterNode, Push, Op, Draw, Pop, LeaveNode };
    Kind kind = Kind::Push;
    std::uint32_t node = 0;  // the node's preorder index (Draw::node), for every event
    // The pushes open after the event: 1 inside the root's push, 2 in a child's...
    std::size_t depth = 0;
    TraceOp op;     // Op
    Draw draw;      // Draw: exactly as traverse() gives it
    glm::mat4 top{1.0f};  // the stack's top after the event
    // Draw: the node's edge times the geometry's own transform (what this node adds), and
    // the parameters read on the way (the path's edges and the geometry's transform),
    // each once, in first-read order.
    glm::mat4 local{1.0f};
    std::vector<std::uint32_t> parameters;
};

struct Trace {
    std::vector<TraceEvent> events;
    std::size_t maxDepth = 0;  // the most pushes open at once

    DrawList draws() const;  // the Draw events' draws, in order
};

// Throws as traverse() does (a rotation axis a parameter made zero, naming the node).
Trace traceTraversal(const Scene& scene, std::span<const float> parameters);

}  // namespace vkphong::scene
