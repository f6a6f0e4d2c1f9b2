#include "viewer_panel.h"

#include "render/shading.h"

#include <imgui.h>

#include <glm/glm.hpp>
#include <string>

namespace vkphong::app {
namespace {

void parameterSliders(scene::Controls& controls) {
    const auto& params = controls.parameters();
    for (std::size_t i = 0; i < params.size(); ++i) {
        float value = controls.parameterValues()[i];
        const bool selected = i == controls.selectedParameter();
        const std::string label = (selected ? "> " : "  ") + params[i].name;
        const bool changed = params[i].min && params[i].max
                                 ? ImGui::SliderFloat(label.c_str(), &value, *params[i].min, *params[i].max)
                                 : ImGui::DragFloat(label.c_str(), &value, controls.step(i));
        if (changed) controls.setParameter(i, value);
        if (ImGui::IsItemActivated()) controls.selectParameter(i);
    }
}

void shadingCombo(scene::Controls& controls) {
    const auto current = static_cast<render::ShadingMode>(controls.shading());
    if (!ImGui::BeginCombo("shading", render::shadingModeName(current))) return;
    for (uint32_t m = 0; m < controls.shadingModes(); ++m) {
        const auto mode = static_cast<render::ShadingMode>(m);
        const std::string label = std::to_string(m) + ": " + render::shadingModeName(mode);
        if (ImGui::Selectable(label.c_str(), m == controls.shading())) controls.setShading(m);
    }
    ImGui::EndCombo();
}

void lightEditors(scene::Scene& scene) {
    ImGui::ColorEdit3("La (ambient)", &scene.ambient.x);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        scene::Light& light = scene.lights[i];
        glm::vec3 direction = light.toLight;
        ImGui::Text("light %zu (directional)", i);
        // Kept a unit vector, as the loader leaves it; a zero vector is not taken.
        if (ImGui::DragFloat3("to light", &direction.x, 0.01f, -1.0f, 1.0f) && glm::length(direction) > 1e-4f)
            light.toLight = glm::normalize(direction);
        ImGui::ColorEdit3("Ld", &light.intensity.x);
        ImGui::PopID();
    }
}

bool materialEditors(scene::Scene& scene) {
    bool changed = false;
    for (scene::Material& m : scene.materials) {
        if (!ImGui::TreeNode(m.name.c_str())) continue;
        changed |= ImGui::ColorEdit3("ke", &m.ke.x);
        changed |= ImGui::ColorEdit3("ka", &m.ka.x);
        changed |= ImGui::ColorEdit3("kd", &m.kd.x);
        changed |= ImGui::ColorEdit3("ks", &m.ks.x);  // the specular modes' coefficient
        changed |= ImGui::DragFloat("shininess", &m.shininess, 0.5f, 0.0f, 1000.0f);
        ImGui::TreePop();
    }
    return changed;
}

}  // namespace

PanelChanges drawPanel(scene::Scene& scene, scene::Controls& controls, const PanelStatus& status) {
    PanelChanges changes;
    ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize({360, 0}, ImGuiCond_FirstUseEver);
    ImGui::Begin("vkphong");
    // Tab and Shift+Tab pick a joint (README): ImGui must not use them to move its focus,
    // which activated a slider's text field and sent number keys into it.
    ImGui::PushAllowKeyboardFocus(false);
    ImGui::PushItemWidth(ImGui::GetWindowWidth() * 0.5f);  // room for the parameter names
    ImGui::Text("%s", status.sceneName.c_str());
    ImGui::Text("%.2f ms/frame (%.0f fps), %s", status.frameMs, status.frameMs > 0 ? 1000.0f / status.frameMs : 0.0f,
                status.surface.c_str());
    if (!status.error.empty()) {
        ImGui::PushTextWrapPos(0.0f);  // wrap at the window's edge: errors are long
        ImGui::TextColored({1.0f, 0.35f, 0.3f, 1.0f}, "%s", status.error.c_str());
        ImGui::PopTextWrapPos();
    }
    shadingCombo(controls);
    if (ImGui::CollapsingHeader("parameters", ImGuiTreeNodeFlags_DefaultOpen)) parameterSliders(controls);
    if (ImGui::CollapsingHeader("lights")) lightEditors(scene);
    if (ImGui::CollapsingHeader("materials")) changes.materials = materialEditors(scene);
    ImGui::TextDisabled("drag: orbit   right drag: pan   wheel: dolly");
    ImGui::TextDisabled("R: reset camera   0-3: shading   F1: panel");
    ImGui::TextDisabled("Tab or [ ]: pick a joint   arrows: move it");
    ImGui::TextDisabled("F5: reload shaders   F12: screenshot");
    if (!status.note.empty()) ImGui::TextColored({0.5f, 0.9f, 0.5f, 1.0f}, "%s", status.note.c_str());
    ImGui::PopItemWidth();
    ImGui::PopAllowKeyboardFocus();
    ImGui::End();
    return changes;
}

}  // namespace vkphong::app
