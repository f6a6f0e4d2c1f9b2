// GLFW input to the viewer's plain-logic state: mouse drags and scroll to the orbit
// camera, keys through the key table to apply(). Installed before ImGui's callbacks,
// which chain to these; the mouse over the panel and keys while a value is typed into a
// slider are the panel's, every other key is the viewer's.
#pragma once

#include "viewer/imgui_layer.h"
#include "viewer/view_state.h"

#include "platform/window.h"
#include "viewer/controls.h"
#include "viewer/orbit_camera.h"

#include <vector>

namespace vkphong::viewer {

struct Input {
    viewer::OrbitCamera* camera = nullptr;
    viewer::Controls* controls = nullptr;
    ViewState* view = nullptr;
    const ImguiLayer* ui = nullptr;   // set once the UI exists
    std::vector<Request> requests;    // for the frame loop, in the order pressed
    bool rotating = false, panning = false;
    double lastX = 0, lastY = 0;
    // A left click without a drag (moved less than kClickSlop pixels): Request::Probe,
    // with the pixel pressed.
    static constexpr double kClickSlop = 3.0;
    double pressX = 0, pressY = 0;
    bool dragged = false;
};

// Stores `input` as the window's user pointer and installs the callbacks.
void installInputCallbacks(const platform::Window& window, Input& input);

}  // namespace vkphong::viewer
