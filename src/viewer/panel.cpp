#include "panel.h"

#include "uniform_panel.h"

#include "viewer/key_bindings.h"

#include "viewer/edits.h"

#include <imgui.h>

#include <algorithm>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::viewer {
namespace {

// The scene's own parameters (`modelNodes` false), or the components of the animated
// glTF nodes, which a walking figure has hundreds of: those under a closed tree node.
void parameterSliders(viewer::Controls& controls, ViewState& view, bool modelNodes) {
    const auto& params = controls.parameters();
    for (std::size_t i = 0; i < params.size(); ++i) {
        if (params[i].modelNode != modelNodes) continue;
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

// The spot's cone: cutoff 0..90 or, ticked, 180 (no cone), and the exponent.
bool coneFields(scene::Light& light) {
    bool noCone = light.cutoff == scene::kNoCone;
    bool edited = false;
    if (ImGui::Checkbox("no cone (cutoff 180)", &noCone)) {
        light.cutoff = noCone ? scene::kNoCone : 45.0f;
        edited = true;
    }
    if (!noCone) edited |= ImGui::SliderFloat("cutoff", &light.cutoff, 0.0f, 90.0f, "%.1f deg");
    edited |= ImGui::SliderFloat("exponent", &light.exponent, 0.0f, 128.0f);
    return edited;
}

// The fields of `light`'s type; scene/edits.h then keeps them within what a file may say.
bool lightFields(scene::Light& light) {
    bool edited = false;
    if (light.type == scene::Light::Type::Directional) {
        edited |= ImGui::DragFloat3("to light", &light.toLight.x, 0.01f, -1.0f, 1.0f);
    } else {
        edited |= ImGui::DragFloat3("position", &light.position.x, 0.05f);
    }
    if (light.type == scene::Light::Type::Spot) {
        edited |= ImGui::DragFloat3("direction", &light.direction.x, 0.01f, -1.0f, 1.0f);
        edited |= coneFields(light);
    }
    // Intensities are not colours: HDR lets them pass 1 (a lamp of 3 falling off with d^2).
    edited |= ImGui::ColorEdit3("Ld", &light.intensity.x, ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float);
    if (light.type != scene::Light::Type::Directional) {
        edited |= ImGui::DragFloat3("k0 k1 k2", &light.attenuation.x, 0.01f, 0.0f, 1e6f);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("att = 1 / (k0 + k1 d + k2 d^2); not all zero");
    }
    return edited;
}

// One light's tree node, numbered as the frame's lights and the markers are; returns
// the edited light when a field changed.
std::optional<scene::Light> lightEditor(std::size_t number, const scene::Light& light, const std::string& holder) {
    std::optional<scene::Light> out;
    ImGui::PushID(static_cast<int>(number));
    std::string label = "light ";  // appended, not a + chain: GCC 12's false -Wrestrict
    label += std::to_string(number);
    label += " (";
    label += scene::lightTypeName(light.type);
    label += ")";
    label += holder;
    if (ImGui::TreeNode(label.c_str())) {
        scene::Light edited = light;
        if (lightFields(edited)) out = edited;
        ImGui::TreePop();
    }
    ImGui::PopID();
    return out;
}

// The scene's lights (world space), then the nodes' lights in traversal order (each in
// its node's frame), numbered as worldLights() orders them.
void lightEditors(scene::Scene& scene, ViewState& view) {
    ImGui::Checkbox("show light markers (L)", &view.lightMarkers);
    glm::vec3 la = scene.ambient;
    if (ImGui::ColorEdit3("La (ambient)", &la.x, ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float))
        viewer::setAmbient(scene, la);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (auto edited = lightEditor(i, scene.lights[i], "")) viewer::setLight(scene, i, *edited);
    }
    const std::vector<viewer::NodeLightRef> refs = viewer::nodeLights(scene);
    for (std::size_t k = 0; k < refs.size(); ++k) {
        std::string holder = ", node ";
        holder += refs[k].nodeName.empty() ? "(unnamed)" : refs[k].nodeName.c_str();
        const scene::Light* light = viewer::findNodeLight(scene, refs[k]);
        if (auto edited = lightEditor(scene.lights.size() + k, *light, holder)) viewer::setNodeLight(scene, refs[k], *edited);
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
        if (edited) changed |= viewer::setMaterial(scene, i, m);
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
    ImGui::Text("camera: %s (key O)", status.camera.c_str());
    ImGui::Text("%.2f ms/frame (%.0f fps), %s", status.frameMs, status.frameMs > 0 ? 1000.0f / status.frameMs : 0.0f,
                status.surface.c_str());
    if (!status.error.empty()) {
        ImGui::PushTextWrapPos(0.0f);  // wrap at the window's edge: errors are long
        ImGui::TextColored({1.0f, 0.35f, 0.3f, 1.0f}, "%s", status.error.c_str());
        ImGui::PopTextWrapPos();
    }
    if (!status.note.empty()) ImGui::TextColored({0.5f, 0.9f, 0.5f, 1.0f}, "%s", status.note.c_str());
}

// The clock, for a scene with an animation: play/pause and a time slider that scrubs.
void animationControls(const scene::Scene& scene, viewer::Controls& controls, AnimationClock& clock) {
    if (!scene.animation) return;
    if (ImGui::Button(clock.playing() ? "pause (Space)" : "play (Space)")) clock.togglePlaying();
    ImGui::SameLine();
    float t = clock.time();
    const float end = std::max(scene.animation->duration, 1e-3f);
    if (ImGui::SliderFloat("time (s)", &t, 0.0f, end, "%.2f")) clock.scrub(t, scene, controls);
}

// After a resize, the panel back on screen, title bar first: ImGui's own clamp keeps a
// padding that a display of 1x1 or 2x2 cannot hold, and left the window off it for good.
// Only when the display's size changed, so the user may still drag it part way off.
void keepOnScreenAfterResize() {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGuiStorage* storage = ImGui::GetStateStorage();  // the window's: no global of ours
    const ImGuiID widthKey = ImGui::GetID("display width"), heightKey = ImGui::GetID("display height");
    if (storage->GetFloat(widthKey, -1.0f) == display.x && storage->GetFloat(heightKey, -1.0f) == display.y) return;
    storage->SetFloat(widthKey, display.x);
    storage->SetFloat(heightKey, display.y);
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    const ImVec2 kept{std::clamp(pos.x, 0.0f, std::max(0.0f, display.x - size.x)),
                      std::clamp(pos.y, 0.0f, std::max(0.0f, display.y - ImGui::GetFrameHeight()))};
    if (kept.x != pos.x || kept.y != pos.y) ImGui::SetWindowPos(kept);
}

}  // namespace

PanelChanges drawPanel(scene::Scene& scene, viewer::Controls& controls, ViewState& view, AnimationClock& clock,
                       glsl::UserValues& uniforms, const PanelStatus& status,
                       const std::function<void()>& instruments) {
    PanelChanges changes;
    ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize({360, 0}, ImGuiCond_FirstUseEver);
    ImGui::Begin("vkphong");
    keepOnScreenAfterResize();
    // Tab and Shift+Tab pick a joint (the key table): ImGui must not use them to move its
    // focus, which activated a slider's text field and sent number keys into it.
    ImGui::PushAllowKeyboardFocus(false);
    ImGui::PushItemWidth(ImGui::GetWindowWidth() * 0.5f);  // room for the parameter names
    statusLines(status);
    shadingCombo(view);
    if (ImGui::CollapsingHeader("parameters", ImGuiTreeNodeFlags_DefaultOpen)) {
        animationControls(scene, controls, clock);
        parameterSliders(controls, view, false);
        const auto& params = controls.parameters();
        const auto nodes = std::count_if(params.begin(), params.end(), [](const scene::Parameter& p) { return p.modelNode; });
        if (nodes && ImGui::TreeNode("animated nodes", "animated glTF nodes (%d values)", int(nodes))) {
            parameterSliders(controls, view, true);
            ImGui::TreePop();
        }
    }
    uniformControls(uniforms);
    if (ImGui::CollapsingHeader("lights")) lightEditors(scene, view);
    if (ImGui::CollapsingHeader("materials")) changes.materials = materialEditors(scene);
    if (instruments) instruments();
    keyHelp();
    ImGui::PopItemWidth();
    ImGui::PopAllowKeyboardFocus();
    ImGui::End();
    return changes;
}

}  // namespace vkphong::viewer
