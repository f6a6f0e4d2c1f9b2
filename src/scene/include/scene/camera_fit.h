// Camera fitting (docs/scene_format.md, "Camera fitting"): the bounding sphere of everything
// drawn, a camera moved along its view direction until that sphere fills the frame, and
// near/far planes that enclose it. What `"camera": {"fit": true}`, a model file as the
// scene, and a command line's --fit use.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>
#include <optional>
#include <span>

namespace vkphong::scene {

struct BoundingSphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};

// Every vertex of every draw at these parameter values, through the draw's model matrix:
// centred on the box around them, the radius the farthest one's distance. None when
// nothing is drawn. Throws std::invalid_argument as traverse() does.
std::optional<BoundingSphere> drawnBounds(const Scene& scene, std::span<const float> parameters);

// `camera` moved along its own view direction (center - eye), up and fovy kept, to where
// the sphere just fits both the vertical field of view and the horizontal one at
// `aspect` (width / height): centre at the sphere's centre, distance r / sin(half the
// narrower field); near and far as encloseSphere gives them. An orthographic camera is
// placed the same way and its height set to 2r / min(1, aspect), so the sphere touches
// the top and bottom (or, taller than wide, the sides). A radius of 0 counts as 1.
Camera fitCamera(const Camera& camera, const BoundingSphere& sphere, float aspect);

// near and far enclosing the sphere as seen from the camera's eye along its view
// direction, 1% to spare on each side. From inside the sphere (or in front of it) near is
// far / 10000, so depth keeps its precision.
void encloseSphere(Camera& camera, const BoundingSphere& sphere);

// The scene's camera fitted to what it draws at these values, or left as it is when
// nothing is drawn; what a program calls with the image's aspect when Camera::fit is set
// or --fit is given.
Camera fitSceneCamera(const Scene& scene, std::span<const float> parameters, float aspect);

// The direction a fitted camera looks from when none is given: above, to the right and
// in front of the model (the contract's example).
inline constexpr glm::vec3 kDefaultFitDirection{1.0f, 0.8f, 1.2f};

}  // namespace vkphong::scene
