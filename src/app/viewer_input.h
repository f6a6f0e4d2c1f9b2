// GLFW input to the viewer's plain-logic controllers: mouse drags and scroll to the
// orbit camera, keys to the controls. Installed before ImGui's callbacks, which
// chain to these; input ImGui wants (its panel is under the cursor) is not passed on.
#pragma once

#include "imgui_layer.h"

#include "platform/window.h"
#include "scene/controls.h"
#include "scene/orbit_camera.h"

namespace vkphong::app {

struct ViewerInput {
    scene::OrbitCamera* camera = nullptr;
    scene::Controls* controls = nullptr;
    const ImguiLayer* ui = nullptr;        // set once the UI exists
    scene::KeyAction pending = scene::KeyAction::None;  // for the loop to act on
    bool rotating = false, panning = false;
    double lastX = 0, lastY = 0;
};

// Stores `input` as the window's user pointer and installs the callbacks.
void installInputCallbacks(const platform::Window& window, ViewerInput& input);

}  // namespace vkphong::app
