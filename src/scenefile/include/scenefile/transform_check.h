// Finds geometry that a singular transform (a zero scale, a matrix of rank below 3)
// flattens, naming the transform to blame, so that a program can warn once after
// loading instead of drawing degenerate triangles silently.
#pragma once

#include "scenefile/node_paths.h"

#include "scene/scene.h"

#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

namespace vkphong::scenefile {

// Whether the upper 3x3 of `m` is singular for drawing: |det| <= kSingularRatio times
// the product of its column lengths (Hadamard's bound on |det|, so the ratio does not
// change with scale). A zero column makes both 0: singular. A thin but invertible scale
// such as [1, 0.001, 1] keeps the ratio 1 and is not singular; a shear that makes two
// columns nearly parallel is.
inline constexpr double kSingularRatio = 1e-6;
bool isSingular(const glm::mat4& m);

// One message per culprit, in file order, each "FILE: PATH: ...":
//   - an edge whose transform is singular above some flat draw:
//     "scene.json: root.children[1].transform[0].scale: singular transform (determinant 0): geometry below is flat"
//     (the edge's first singular operation; its children's draws are not named again)
//   - a geometry item's own singular operation: "...: this geometry is flat"
//   - a flat draw no single operation explains (a product of near-singular ones):
//     "scene.json: root.geometry[0]: singular model matrix (determinant 1e-12): this geometry is flat"
// `paths` from the reader (loadScene, sceneForModel) name the nodes; `parameters` as for
// traverse(). A scene that traversal refuses (a rotation axis that
// the parameters make zero) gives no messages: traversal reports it.
std::vector<std::string> singularTransformWarnings(const scene::Scene& scene, const NodePaths& paths,
                                                   std::span<const float> parameters);

}  // namespace vkphong::scenefile
