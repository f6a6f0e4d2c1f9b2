#include "scene/traverse.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <stdexcept>
#include <string>

namespace vkphong::scene {
namespace {

glm::vec3 resolve3(const std::array<Value, 3>& v, std::span<const float> parameters) {
    return {resolve(v[0], parameters), resolve(v[1], parameters), resolve(v[2], parameters)};
}

// The rotation by the quaternion (x, y, z, w) the values give, normalised first (the
// components are parameters: --set or an animation's CUBICSPLINE can leave it off unit
// length); all zeros is the identity rather than a NaN matrix.
glm::mat4 resolveQuaternion(const TransformOp& op, std::span<const float> parameters) {
    const glm::vec3 xyz = resolve3(op.vector, parameters);
    const glm::quat q(resolve(op.angle, parameters), xyz.x, xyz.y, xyz.z);  // glm takes w first
    const float length = glm::length(q);
    if (!(length > 0.0f)) return glm::mat4(1.0f);
    return glm::mat4_cast(q / length);
}

glm::mat4 resolveMatrix(const MatrixValues<Value>& v, std::span<const float> parameters) {
    glm::mat4 m(1.0f);
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) m[column][row] = resolve(v[4 * column + row], parameters);
    }
    return m;
}

// A parameter can make a rotation axis zero only at traversal time; name the node.
void applyNamed(const Transform& t, std::span<const float> parameters, MatrixStack& stack,
                const std::string& node) {
    try {
        apply(t, parameters, stack);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument((node.empty() ? std::string("unnamed node") : "node \"" + node + "\"") + ": " +
                                    e.what());
    }
}

// `d` turned by the upper 3x3 of `m`, normalised; `d` itself where m flattens it to zero.
glm::vec3 turned(const glm::mat4& m, const glm::vec3& d) {
    const glm::vec3 t = glm::mat3(m) * d;
    const float length = glm::length(t);
    return length > 0.0f && std::isfinite(length) ? t / length : d;
}

struct Out {
    DrawList& draws;
    std::vector<Light>* lights;  // null: not wanted
    std::uint32_t nextNode = 0;  // the preorder index the next node visited takes
};

void visit(const Node& node, std::span<const float> parameters, MatrixStack& stack, Out& out) {
    const std::uint32_t index = out.nextNode++;
    stack.push();
    applyNamed(node.transform, parameters, stack, node.name);
    if (out.lights) {
        for (const Light& light : node.lights) out.lights->push_back(placed(light, stack.top()));
    }
    for (std::uint32_t k = 0; k < node.geometry.size(); ++k) {
        const Geometry& g = node.geometry[k];
        stack.push();
        applyNamed(g.transform, parameters, stack, node.name);
        const glm::mat4& model = stack.top();
        out.draws.push_back(
            {index, k, g.mesh, g.material, model, normalMatrix(model), glm::determinant(glm::mat3(model)) < 0.0f});
        stack.pop();
    }
    for (const Node& child : node.children) visit(child, parameters, stack, out);
    stack.pop();
}

}  // namespace

Light placed(const Light& light, const glm::mat4& m) {
    Light out = light;
    out.position = glm::vec3(m * glm::vec4(light.position, 1.0f));
    out.direction = turned(m, light.direction);
    out.toLight = turned(m, light.toLight);
    return out;
}

float resolve(const Value& v, std::span<const float> parameters) {
    float x = v.number;
    if (v.parameter) {
        if (*v.parameter >= parameters.size()) {
            throw std::out_of_range("parameter index " + std::to_string(*v.parameter) + " out of range (" +
                                    std::to_string(parameters.size()) + " values)");
        }
        x = parameters[*v.parameter];
    }
    return v.negate ? -x : x;
}

void apply(const Transform& t, std::span<const float> parameters, MatrixStack& stack) {
    for (const TransformOp& op : t) {
        switch (op.kind) {
        case TransformOp::Kind::Translate: stack.translate(resolve3(op.vector, parameters)); break;
        case TransformOp::Kind::Rotate:
            stack.rotate(resolve(op.angle, parameters), resolve3(op.vector, parameters));
            break;
        case TransformOp::Kind::Scale: stack.scale(resolve3(op.vector, parameters)); break;
        case TransformOp::Kind::Matrix: stack.multiply(resolveMatrix(op.matrix, parameters)); break;
        case TransformOp::Kind::Quaternion: stack.multiply(resolveQuaternion(op, parameters)); break;
        }
    }
}

DrawList traverse(const Scene& scene, std::span<const float> parameters, MatrixStack& stack,
                  std::vector<Light>* nodeLights) {
    DrawList draws;
    const std::size_t depth = stack.depth();
    try {
        Out out{draws, nodeLights};
        visit(scene.root, parameters, stack, out);
    } catch (...) {
        while (stack.depth() > depth) stack.pop();  // the stack is as on entry, even then
        throw;
    }
    return draws;
}

std::vector<Light> worldLights(const Scene& scene, std::span<const float> parameters) {
    std::vector<Light> lights = scene.lights;
    MatrixStack stack;
    (void)traverse(scene, parameters, stack, &lights);
    return lights;
}

glm::mat4 nodeMatrix(const Node& root, std::span<const std::size_t> childPath, std::span<const float> parameters) {
    MatrixStack stack;
    const Node* node = &root;
    apply(node->transform, parameters, stack);
    for (const std::size_t i : childPath) {
        node = &node->children.at(i);
        apply(node->transform, parameters, stack);
    }
    return stack.top();
}

// A singular matrix (a zero scale) has no inverse; its cofactor matrix, which is
// det * inverse-transpose, still maps the surviving faces' normals the right way.
glm::mat3 normalMatrix(const glm::mat4& model) {
    const glm::mat3 m(model);
    const float det = glm::determinant(m);
    if (det != 0.0f) return glm::inverse(glm::transpose(m));
    glm::mat3 cofactor;
    for (int c = 0; c < 3; ++c) cofactor[c] = glm::cross(m[(c + 1) % 3], m[(c + 2) % 3]);
    return cofactor;
}

}  // namespace vkphong::scene
