// An OpenGL-style matrix stack: every operation multiplies the current matrix on the
// right, exactly like glTranslate/glRotate/glScale/glMultMatrix, and push/pop save
// and restore it. Traversal keeps one of these instead of recomputing products.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace vkphong::scene {

// glRotate's matrix for `degrees` about `axis` (normalised here; must be non-zero).
glm::mat4 rotation(float degrees, glm::vec3 axis);

// gluLookAt: world to eye coordinates.
glm::mat4 lookAt(glm::vec3 eye, glm::vec3 center, glm::vec3 up);

// gluPerspective for Vulkan clip space: depth maps to [0, 1] and +y in eye space is
// up in the image (row 0 of the image is the top), fovy in degrees.
glm::mat4 perspective(float fovyDegrees, float aspect, float near, float far);

// glOrtho(-height*aspect/2, height*aspect/2, -height/2, height/2, near, far) for Vulkan
// clip space, with the same conventions as perspective(): depth maps to [0, 1], +y up.
glm::mat4 orthographic(float height, float aspect, float near, float far);

class MatrixStack {
public:
    MatrixStack();  // holds one identity matrix

    void loadIdentity();
    void translate(glm::vec3 t);
    void rotate(float degrees, glm::vec3 axis);
    void scale(glm::vec3 s);
    void multiply(const glm::mat4& m);  // current = current * m

    void push();  // duplicates the top
    void pop();   // throws std::logic_error when it would empty the stack

    const glm::mat4& top() const { return stack_.back(); }
    std::size_t depth() const { return stack_.size(); }

private:
    std::vector<glm::mat4> stack_;
};

}  // namespace vkphong::scene
