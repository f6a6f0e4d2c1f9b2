#include "default_material.h"

namespace vkphong::import {

scene::Material defaultModelMaterial() {
    scene::Material m;
    m.name = "default";
    m.kd = m.ka = glm::vec3(0.8f);
    m.kaFollowsKd = true;
    m.ks = glm::vec3(0.04f);
    m.shininess = 30.0f;
    return m;
}

}  // namespace vkphong::import
