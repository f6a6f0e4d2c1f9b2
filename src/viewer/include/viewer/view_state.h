// What the viewer shows besides the scene's parameters: the shading mode, the panel,
// the joint the arrow keys move. Keys and the panel change it through apply(), so the
// bindings are unit tested without a window.
#pragma once

#include "viewer/key_bindings.h"

#include "render/shading.h"
#include "viewer/controls.h"
#include "viewer/orbit_camera.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace vkphong::viewer {

// What the image shows (docs/instruments.md): the lit scene, its eye depth as grey, or
// each draw in its own colour.
enum class ViewMode : std::uint32_t { Color = 0, Depth = 1, Ids = 2 };
const char* viewModeName(ViewMode mode);  // "color", "depth", "ids"
std::optional<ViewMode> parseViewMode(std::string_view name);

struct ViewState {
    render::ShadingMode shading = render::ShadingMode::Diffuse;
    render::Term term = render::Term::All;  // --term, then the T key
    ViewMode image = ViewMode::Color;
    // Draw stepping: only the first `drawLimit` draws of the frame's list (none: all of
    // them); `drawCount` is the frame's whole count, kept up to date by the viewer.
    std::optional<std::size_t> drawLimit;
    std::size_t drawCount = 0;
    bool panelVisible = true;
    // Part of the UI layer, so drawn only with the panel; off at start so that the panel
    // alone is what a plain `view` adds to the frame.
    bool lightMarkers = false;
    std::size_t selectedJoint = 0;  // index into the scene's parameters
};

// What an action asks of the viewer beyond the state changed here.
enum class Request { None, ResetCamera, FrameAll, ToggleProjection, TogglePlay, ReloadShaders, Screenshot, Quit, Probe };

// Carries out `action` on the view state and the parameters (clamped, as the sliders).
Request apply(Action action, ViewState& view, viewer::Controls& controls);

// Request::FrameAll: the camera fitted to what `scene` draws at `parameters` at the
// window's `aspect`, looking the way it looks now (scene/camera_fit.h); left as it is
// when nothing is drawn.
void frameAll(viewer::OrbitCamera& camera, const scene::Scene& scene, std::span<const float> parameters, float aspect);

// The projection and the number that sizes the view, for the panel:
// "perspective, fovy 45" or "orthographic, height 4.25" (3 significant digits).
std::string cameraSummary(const scene::Camera& camera);

// After a scene reload: the selection stays on the parameter of the same name if it
// still exists (`oldName`), else goes to the first.
void keepSelection(ViewState& view, const viewer::Controls& controls, const std::string& oldName);

}  // namespace vkphong::viewer
