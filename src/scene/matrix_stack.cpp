#include "scene/matrix_stack.h"

#include <cmath>
#include <stdexcept>

namespace vkphong::scene {

// The glRotate man page's matrix, written out (glm is column-major: m[column][row]).
// A zero (or non-finite) axis has no direction: std::invalid_argument, since OpenGL's
// result for it is undefined and a scene parameter can make one at traversal time.
glm::mat4 rotation(float degrees, glm::vec3 axis) {
    const float length = glm::length(axis);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        throw std::invalid_argument("rotation axis must not be zero");
    }
    const glm::vec3 u = axis / length;
    const float x = u.x, y = u.y, z = u.z;
    const float radians = glm::radians(degrees);
    const float c = std::cos(radians), s = std::sin(radians), t = 1.0f - c;

    glm::mat4 m(1.0f);
    m[0][0] = x * x * t + c;     m[1][0] = x * y * t - z * s; m[2][0] = x * z * t + y * s;
    m[0][1] = y * x * t + z * s; m[1][1] = y * y * t + c;     m[2][1] = y * z * t - x * s;
    m[0][2] = x * z * t - y * s; m[1][2] = y * z * t + x * s; m[2][2] = z * z * t + c;
    return m;
}

// gluLookAt: rows s, u, -f, then a translation by -eye.
glm::mat4 lookAt(glm::vec3 eye, glm::vec3 center, glm::vec3 up) {
    const glm::vec3 f = glm::normalize(center - eye);
    const glm::vec3 s = glm::normalize(glm::cross(f, up));
    const glm::vec3 u = glm::cross(s, f);

    glm::mat4 m(1.0f);
    m[0][0] = s.x;  m[1][0] = s.y;  m[2][0] = s.z;
    m[0][1] = u.x;  m[1][1] = u.y;  m[2][1] = u.z;
    m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
    m[3][0] = -glm::dot(s, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = glm::dot(f, eye);
    return m;
}

// gluPerspective with two changes for Vulkan: z_clip/w_clip runs from 0 at the near
// plane to 1 at the far plane, and row 1 is negated because Vulkan's NDC y = -1 is the
// top of the image. The negation keeps counter-clockwise (seen by the viewer) triangles
// counter-clockwise on screen, so VK_FRONT_FACE_COUNTER_CLOCKWISE matches OpenGL.
glm::mat4 perspective(float fovyDegrees, float aspect, float near, float far) {
    const float f = 1.0f / std::tan(glm::radians(fovyDegrees) / 2.0f);
    glm::mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = -f;
    m[2][2] = far / (near - far);
    m[3][2] = far * near / (near - far);
    m[2][3] = -1.0f;
    return m;
}

glm::mat4 orthographic(float height, float aspect, float near, float far) {
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / (height * aspect);
    m[1][1] = -2.0f / height;           // Vulkan's y points down the image
    m[2][2] = 1.0f / (near - far);      // z_eye = -near -> 0, -far -> 1
    m[3][2] = near / (near - far);
    return m;
}

MatrixStack::MatrixStack() : stack_{glm::mat4(1.0f)} {}

void MatrixStack::loadIdentity() { stack_.back() = glm::mat4(1.0f); }

void MatrixStack::translate(glm::vec3 t) {
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(t, 1.0f);
    multiply(m);
}

void MatrixStack::rotate(float degrees, glm::vec3 axis) { multiply(rotation(degrees, axis)); }

void MatrixStack::scale(glm::vec3 s) {
    glm::mat4 m(1.0f);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    multiply(m);
}

void MatrixStack::multiply(const glm::mat4& m) { stack_.back() = stack_.back() * m; }

void MatrixStack::push() { stack_.push_back(stack_.back()); }

void MatrixStack::pop() {
    if (stack_.size() <= 1) {
        throw std::logic_error("MatrixStack::pop: would remove the last matrix");
    }
    stack_.pop_back();
}

}  // namespace vkphong::scene
