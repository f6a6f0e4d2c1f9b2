#include "panel.h"

#include "key_bindings.h"

#include "scene/edits.h"

#include <imgui.h>

#include <glm/glm.hpp>
#include <string>

namespace vkphong::viewer {
namespace {

void parameterSliders(scene::Controls& controls, ViewState& view) {
    const auto& params = controls.parameters();
    for (std::size_t i = 0; i < params.size(); ++i) {
        float value = controls.parameterValues()[i];
        const bool selected = i == view.selectedJoint;
        const std::string label = (selected ? "> " : "  ") + params[i].name;
        const bool changed = params[i].min && params[i].max
                                 ? ImGui::SliderFloat(label.c_str(), &value, *params[i].min, *params[i].max)
                                 : ImGui::DragFloat(label.c_str(), &value, controls.step(i));
        if (changed) controls.setParameter(i, value);
        if (ImGui::IsItemActivated()) view.selectedJoint = i;
    }
}

void shadingCombo(ViewState& view) {
    if (!ImGui::BeginCombo("shading", render::shadingModeName(view.shading))) return;
    for (uint32_t m = 0; m < render::kShadingModeCount; ++m) {
        const auto mode = static_cast<render::ShadingMode>(m);
        const std::string label = std::to_string(m) + ": " + render::shadingModeName(mode);
        if (ImGui::Selectable(label.c_str(), mode == view.shading)) view.shading = mode;
    }
    ImGui::EndCombo();
}

void lightEditors(scene::Scene& scene) {
    glm::vec3 la = scene.ambient;
    if (ImGui::ColorEdit3("La (ambient)", &la.x)) scene::setAmbient(scene, la);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        scene::Light light = scene.lights[i];
        ImGui::Text("light %zu (directional)", i);
        const bool moved = ImGui::DragFloat3("to light", &light.toLight.x, 0.01f, -1.0f, 1.0f);
        const bool tinted = ImGui::ColorEdit3("Ld", &light.intensity.x);
        if (moved || tinted) scene::setLight(scene, i, light);
        ImGui::PopID();
    }
}

bool materialEditors(scene::Scene& scene) {
    bool changed = false;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        scene::Material m = scene.materials[i];
        if (!ImGui::TreeNode(m.name.c_str())) continue;
        bool edited = ImGui::ColorEdit3("ke", &m.ke.x);
        edited |= ImGui::ColorEdit3("ka", &m.ka.x);
        edited |= ImGui::ColorEdit3("kd", &m.kd.x);
        edited |= ImGui::ColorEdit3("ks", &m.ks.x);  // the specular modes' coefficient
        edited |= ImGui::DragFloat("shininess", &m.shininess, 0.5f, 0.0f, 1000.0f);
        if (edited) changed |= scene::setMaterial(scene, i, m);
        ImGui::TreePop();
    }
    return changed;
}

void keyHelp() {
    ImGui::TextDisabled("drag: orbit   right drag: pan   wheel: dolly");
    if (!ImGui::CollapsingHeader("keys")) return;
    for (const KeyBinding& b : keyBindings())
        ImGui::TextDisabled("%.*s: %.*s", int(b.keys.size()), b.keys.data(), int(b.does.size()), b.does.data());
}

void statusLines(const PanelStatus& status) {
    ImGui::Text("%s", status.sceneName.c_str());
    ImGui::Text("camera: %s (O switches)", status.camera.c_str());
    ImGui::Text("%.2f ms/frame (%.0f fps), %s", status.frameMs, status.frameMs > 0 ? 1000.0f / status.frameMs : 0.0f,
                status.surface.c_str());
    if (!status.error.empty()) {
        ImGui::PushTextWrapPos(0.0f);  // wrap at the window's edge: errors are long
        ImGui::TextColored({1.0f, 0.35f, 0.3f, 1.0f}, "%s", status.error.c_str());
        ImGui::PopTextWrapPos();
    }
    if (!status.note.empty()) ImGui::TextColored({0.5f, 0.9f, 0.5f, 1.0f}, "%s", status.note.c_str());
}

}  // namespace

PanelChanges drawPanel(scene::Scene& scene, scene::Controls& controls, ViewState& view, const PanelStatus& status) {
    PanelChanges changes;
    ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize({360, 0}, ImGuiCond_FirstUseEver);
    ImGui::Begin("vkphong");
    // Tab and Shift+Tab pick a joint (the key table): ImGui must not use them to move its
    // focus, which activated a slider's text field and sent number keys into it.
    ImGui::PushAllowKeyboardFocus(false);
    ImGui::PushItemWidth(ImGui::GetWindowWidth() * 0.5f);  // room for the parameter names
    statusLines(status);
    shadingCombo(view);
    if (ImGui::CollapsingHeader("parameters", ImGuiTreeNodeFlags_DefaultOpen)) parameterSliders(controls, view);
    if (ImGui::CollapsingHeader("lights")) lightEditors(scene);
    if (ImGui::CollapsingHeader("materials")) changes.materials = materialEditors(scene);
    keyHelp();
    ImGui::PopItemWidth();
    ImGui::PopAllowKeyboardFocus();
    ImGui::End();
    return changes;
}

}  // namespace vkphong::viewer
