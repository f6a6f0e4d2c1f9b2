// Walks the scene tree with a matrix stack, the lecture's way: push before a child,
// apply its edge transform on the right, draw, recurse, pop. Emits one Draw per
// piece of geometry as plain data for the renderer.
#pragma once

#include "scene/matrix_stack.h"
#include "scene/scene.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace vkphong::scene {

struct Draw {
    // What drew it (draw_names.h names them): its node's index in the tree's preorder
    // (the root 0) and the geometry's index in that node.
    std::uint32_t node = 0;
    std::uint32_t geometry = 0;
    std::uint32_t mesh = 0;
    std::uint32_t material = 0;
    glm::mat4 model{1.0f};
    glm::mat3 normal{1.0f};  // inverse transpose of mat3(model)
    bool mirrored = false;   // det(model) < 0: the winding flips
};
using DrawList = std::vector<Draw>;

// The value with parameters looked up in `parameters` (Scene::parameters order).
float resolve(const Value& v, std::span<const float> parameters);

// Applies each op of `t` to the stack's top, in order (concatenated on the right).
void apply(const Transform& t, std::span<const float> parameters, MatrixStack& stack);

// The stack's top on entry is the root's parent matrix (normally identity); on
// return the stack is as it was. With `nodeLights`, each node's lights are appended to
// it in traversal order, placed by the node's matrix (placed()).
DrawList traverse(const Scene& scene, std::span<const float> parameters, MatrixStack& stack,
                  std::vector<Light>* nodeLights = nullptr);

// `light` as seen from the frame `m` maps into: position by m, direction and to_light by
// its upper 3x3, normalised (unchanged where m flattens them to zero).
Light placed(const Light& light, const glm::mat4& m);

// Scene::lights, then the nodes' lights placed at these parameter values: every light
// in world space, what a frame is lit by.
std::vector<Light> worldLights(const Scene& scene, std::span<const float> parameters);

// The matrix of the node reached from the root by `childPath` (child indices, one per
// level): the root's edge, then each child's on the right. Throws std::out_of_range for
// a path that leaves the tree.
glm::mat4 nodeMatrix(const Node& root, std::span<const std::size_t> childPath, std::span<const float> parameters);

// The normal matrix of a model matrix: inverse(transpose(mat3(model))).
glm::mat3 normalMatrix(const glm::mat4& model);

}  // namespace vkphong::scene
