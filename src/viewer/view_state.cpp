#include "viewer/view_state.h"

#include "scene/camera_fit.h"
#include "scene/camera_projection.h"

#include <algorithm>
#include <cstdio>

namespace vkphong::viewer {
namespace {

void selectNext(ViewState& view, const viewer::Controls& controls, std::ptrdiff_t delta) {
    const auto n = static_cast<std::ptrdiff_t>(controls.parameters().size());
    if (n == 0) return;
    const auto current = static_cast<std::ptrdiff_t>(view.selectedJoint);
    view.selectedJoint = static_cast<std::size_t>(((current + delta) % n + n) % n);
}

// The selected parameter by `steps` * its step, clamped.
void nudge(const ViewState& view, viewer::Controls& controls, float steps) {
    const std::size_t i = view.selectedJoint;
    if (i >= controls.parameters().size()) return;
    controls.setParameter(i, controls.parameterValues()[i] + steps * controls.step(i));
}

render::Term nextTerm(render::Term term) {
    return static_cast<render::Term>((static_cast<std::uint32_t>(term) + 1) % 5);  // All, ke, ambient, diffuse, specular
}

ViewMode nextView(ViewMode mode) { return static_cast<ViewMode>((static_cast<std::uint32_t>(mode) + 1) % 3); }

// One draw fewer or more; all of them is the end of the steps, and where they start.
void stepDraws(ViewState& view, int delta) {
    std::size_t k = view.drawLimit.value_or(view.drawCount);
    if (delta < 0 && k > 0) --k;
    if (delta > 0 && k < view.drawCount) ++k;
    view.drawLimit = k >= view.drawCount ? std::nullopt : std::optional(k);
}

}  // namespace

const char* viewModeName(ViewMode mode) {
    switch (mode) {
    case ViewMode::Color: return "color";
    case ViewMode::Depth: return "depth";
    case ViewMode::Ids: return "ids";
    }
    return "?";
}

std::optional<ViewMode> parseViewMode(std::string_view name) {
    for (const ViewMode m : {ViewMode::Color, ViewMode::Depth, ViewMode::Ids})
        if (name == viewModeName(m)) return m;
    return std::nullopt;
}

Request apply(Action action, ViewState& view, viewer::Controls& controls) {
    switch (action) {
    case Action::ShadingEmissive: view.shading = render::ShadingMode::Emissive; break;
    case Action::ShadingAmbient: view.shading = render::ShadingMode::Ambient; break;
    case Action::ShadingDiffuse: view.shading = render::ShadingMode::Diffuse; break;
    case Action::ShadingPhong: view.shading = render::ShadingMode::Phong; break;
    case Action::ShadingBlinn: view.shading = render::ShadingMode::Blinn; break;
    case Action::NextJoint: selectNext(view, controls, +1); break;
    case Action::PreviousJoint: selectNext(view, controls, -1); break;
    case Action::JointStepUp: nudge(view, controls, +1.0f); break;
    case Action::JointStepDown: nudge(view, controls, -1.0f); break;
    case Action::JointBigStepUp: nudge(view, controls, +10.0f); break;
    case Action::JointBigStepDown: nudge(view, controls, -10.0f); break;
    case Action::NextTerm: view.term = nextTerm(view.term); break;
    case Action::NextView: view.image = nextView(view.image); break;
    case Action::FewerDraws: stepDraws(view, -1); break;
    case Action::MoreDraws: stepDraws(view, +1); break;
    case Action::TogglePanel: view.panelVisible = !view.panelVisible; break;
    case Action::ToggleLightMarkers: view.lightMarkers = !view.lightMarkers; break;
    case Action::ResetCamera: return Request::ResetCamera;
    case Action::FrameAll: return Request::FrameAll;
    case Action::ToggleProjection: return Request::ToggleProjection;
    case Action::TogglePlay: return Request::TogglePlay;
    case Action::ReloadShaders: return Request::ReloadShaders;
    case Action::Screenshot: return Request::Screenshot;
    case Action::Quit: return Request::Quit;
    }
    return Request::None;
}

void frameAll(viewer::OrbitCamera& camera, const scene::Scene& scene, std::span<const float> parameters, float aspect) {
    if (const std::optional<scene::BoundingSphere> bounds = scene::drawnBounds(scene, parameters))
        camera.frame(scene::fitCamera(camera.camera(), *bounds, aspect));
}

std::string cameraSummary(const scene::Camera& camera) {
    const bool ortho = camera.projection == scene::Camera::Projection::Orthographic;
    char text[64];
    std::snprintf(text, sizeof text, "%s, %s %.3g", scene::projectionName(camera.projection), ortho ? "height" : "fovy",
                  double(ortho ? camera.height : camera.fovy));
    return text;
}

void keepSelection(ViewState& view, const viewer::Controls& controls, const std::string& oldName) {
    const auto& params = controls.parameters();
    const auto it = std::find_if(params.begin(), params.end(), [&](const scene::Parameter& p) { return p.name == oldName; });
    view.selectedJoint = it == params.end() ? 0 : static_cast<std::size_t>(it - params.begin());
}

}  // namespace vkphong::viewer
