// The viewer's Dear ImGui panel: a slider per scene parameter (through Controls, the
// same path as the keys), the shading mode, La, each light (the scene's and the nodes',
// the fields of its type: direction or position, spot cone, Ld, attenuation), whether
// the light markers show, each material's ke/ka/kd/ks and shininess (through
// scene/edits.h), frame time, the last scene/shader error, and the keys from the key
// table. Light edits need no upload: the frame reads the lights every frame.
#pragma once

#include "viewer/animation_clock.h"
#include "viewer/view_state.h"

#include "viewer/controls.h"
#include "glsl/user_values.h"
#include "scene/scene.h"

#include <functional>
#include <string>

namespace vkphong::viewer {

struct PanelStatus {
    std::string sceneName;
    std::string surface;   // e.g. "B8G8R8A8_UNORM, FIFO"
    std::string error;     // the last reload error, empty when none
    float frameMs = 0.0f;  // median time per frame over the last 60 frames
    std::string note;      // e.g. where the last F12 screenshot went
    std::string camera;    // the projection, e.g. "orthographic, height 4.2" (cameraSummary)
};

struct PanelChanges {
    bool materials = false;  // the material buffer must be rewritten
};

// `uniforms`: the shaders' Params values, a control each (uniform_panel.h);
// `instruments` draws the instruments' sections (instrument_panel.h) before the keys.
PanelChanges drawPanel(scene::Scene& scene, viewer::Controls& controls, ViewState& view, AnimationClock& clock,
                       glsl::UserValues& uniforms, const PanelStatus& status,
                       const std::function<void()>& instruments = {});

}  // namespace vkphong::viewer
