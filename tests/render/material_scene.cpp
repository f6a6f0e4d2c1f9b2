#include "material_scene.h"

namespace vkphong::test {

scene::Mesh square(float z, const std::array<glm::vec4, 4>& colors) {
    scene::Mesh mesh;
    for (std::size_t i = 0; i < 4; ++i) {
        scene::Vertex v{};
        v.position = glm::vec3(kCorners[i], z);
        v.normal = {0, 0, 1};
        v.uv = (glm::vec2(kCorners[i].x, -kCorners[i].y) + 1.0f) * 0.5f;
        v.uv1 = v.uv;
        v.color = colors[i];
        mesh.vertices.push_back(v);
    }
    mesh.indices = {0, 3, 2, 0, 2, 1};
    return mesh;
}

scene::Scene squareScene(std::vector<scene::Mesh> meshes, std::vector<scene::Material> materials, glm::vec3 toLight,
                         float La) {
    scene::Scene s;
    s.lights = {{scene::Light::Type::Directional, glm::normalize(toLight), glm::vec3(1.0f)}};
    s.ambient = glm::vec3(La);
    s.camera.eye = {0.0f, 0.0f, 1.0f};
    s.camera.fovy = 90.0f;
    s.camera.near = 0.1f;
    s.camera.far = 3.0f;
    for (uint32_t i = 0; i < meshes.size(); ++i) {
        s.root.geometry.push_back({i, i, {}});
        s.meshNames.push_back("square " + std::to_string(i));
    }
    s.meshes = std::move(meshes);
    s.materials = std::move(materials);
    return s;
}

scene::Texture texture(uint32_t w, uint32_t h, const std::vector<glm::u8vec4>& texels) {
    scene::Texture t;
    t.name = "test texture";
    t.width = w;
    t.height = h;
    for (const glm::u8vec4& c : texels) t.rgba.insert(t.rgba.end(), {c.r, c.g, c.b, c.a});
    t.srgb = false;
    t.sampler.mag = t.sampler.min = scene::Filter::Nearest;
    t.sampler.mipmaps = false;
    return t;
}

scene::Material diffuseOnly(glm::vec3 kd) {
    scene::Material m;
    m.name = "test";
    m.kd = kd;
    return m;
}

glm::vec2 worldAt(uint32_t x, uint32_t y, uint32_t size) {
    const float n = float(size);
    return {(float(x) + 0.5f) / n * 2.0f - 1.0f, 1.0f - (float(y) + 0.5f) / n * 2.0f};
}

}  // namespace vkphong::test
