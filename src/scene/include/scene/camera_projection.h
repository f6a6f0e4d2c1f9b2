// What a Camera's projection means to the renderer and the viewer: its matrix, the eye as
// the shaders see it, and the height of the view at the centre, for either projection.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace vkphong::scene {

// perspective() or orthographic() of the camera at `aspect` (width / height).
glm::mat4 projectionMatrix(const Camera& camera, float aspect);

// The eye as a homogeneous point, what FrameUniforms::eye holds: (eye, 1) for a
// perspective camera; for an orthographic one the point at infinity behind the view,
// (-forward, 0), since every ray then runs along the view axis. Either way the unit
// vector from a surface point P towards the eye is normalize(xyz - w * P).
glm::vec4 homogeneousEye(const Camera& camera);

// The height of the view volume at the centre's depth: `height` for an orthographic
// camera, 2 |center - eye| tan(fovy / 2) for a perspective one.
float viewHeightAtCenter(const Camera& camera);

// The name the scene file uses: "perspective" or "orthographic".
const char* projectionName(Camera::Projection projection);

}  // namespace vkphong::scene
