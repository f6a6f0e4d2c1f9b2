// The pieces of inspect's gl output around the traversal: C literals and comments, the
// mesh functions' names, and the materials, camera and lights as GL 1.x calls, set up
// as tests/glref/gl_reference.cpp sets them.
#pragma once

#include "scene/pose.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace vkphong::capture {

// How a program uses the output, for its opening comment.
extern const char* const kGlUsage;

// A C float literal that reads back as `x`: "30.0f", "1.6f", "1e-07f".
std::string cFloat(float x);
// "{a, b, ...}" of `count` floats.
std::string cFloats(const float* values, std::size_t count);
// `text` safe inside a C comment (no "*/", no line break).
std::string cComment(const std::string& text);

// "draw_" + each mesh name made a C identifier, by mesh index; two that come out the same
// are told apart by "_2", "_3"...
std::vector<std::string> meshFunctionNames(const scene::Scene& scene);

// void vkphong_material(int material): ke, ka, kd by glMaterialfv, specular black (the
// default shading, diffuse, has no specular term).
std::string materialFunction(const scene::Scene& scene);
// void vkphong_clear(void): glClearColor with the background, colour and depth cleared.
std::string clearFunction(const scene::Scene& scene);
// void vkphong_camera(double aspect): GL_PROJECTION (gluPerspective or glOrtho), then
// GL_MODELVIEW holding the view (gluLookAt) and left current.
std::string cameraFunction(const scene::Camera& camera);
// void vkphong_lights(void): La and every light in world space at the pose
// (scene::worldLights), or in eye space where it follows the camera.
std::string lightsFunction(const scene::Scene& scene, const scene::Pose& pose);

}  // namespace vkphong::capture
