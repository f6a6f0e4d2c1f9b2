#include "viewer/input.h"

#include <GLFW/glfw3.h>

#include <cmath>


namespace vkphong::viewer {
namespace {

Input& inputOf(GLFWwindow* window) { return *static_cast<Input*>(glfwGetWindowUserPointer(window)); }

bool uiWantsMouse(const Input& in) { return in.ui && in.ui->wantsMouse(); }

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
    Input& in = inputOf(window);
    if (action == GLFW_RELEASE) return;
    if (in.ui && in.ui->typing()) return;  // a value typed into a slider (Ctrl+click) owns the keys
    const KeyBinding* binding = bindingFor(key, (mods & GLFW_MOD_SHIFT) != 0);
    if (!binding || (action == GLFW_REPEAT && !binding->repeats)) return;  // toggles must not flicker
    const Request request = apply(binding->action, *in.view, *in.controls);
    if (request == Request::ResetCamera) in.camera->reset();
    else if (request == Request::ToggleProjection) in.camera->toggleProjection();
    else if (request == Request::Quit) glfwSetWindowShouldClose(window, GLFW_TRUE);
    else if (request != Request::None) in.requests.push_back(request);
}

void onMouseButton(GLFWwindow* window, int button, int action, int) {
    Input& in = inputOf(window);
    const bool pressed = action == GLFW_PRESS && !uiWantsMouse(in);
    glfwGetCursorPos(window, &in.lastX, &in.lastY);
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        if (action == GLFW_RELEASE && in.rotating && !in.dragged) in.requests.push_back(Request::Probe);
        if (pressed) {
            in.pressX = in.lastX;
            in.pressY = in.lastY;
            in.dragged = false;
        }
        in.rotating = pressed;
    }
    if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) in.panning = pressed;
}

void onCursor(GLFWwindow* window, double x, double y) {
    Input& in = inputOf(window);
    const auto dx = static_cast<float>(x - in.lastX), dy = static_cast<float>(y - in.lastY);
    in.lastX = x;
    in.lastY = y;
    int width = 0, height = 0;
    glfwGetWindowSize(window, &width, &height);
    // Grab and turn: the scene follows the cursor, so the eye moves the other way.
    if (in.rotating) in.camera->orbit(-dx, -dy);
    if (in.rotating && std::hypot(x - in.pressX, y - in.pressY) >= Input::kClickSlop) in.dragged = true;
    if (in.panning) in.camera->pan(dx, dy, static_cast<float>(height));
}

void onScroll(GLFWwindow* window, double, double dy) {
    Input& in = inputOf(window);
    if (!uiWantsMouse(in)) in.camera->dolly(static_cast<float>(dy));
}

}  // namespace

void installInputCallbacks(const platform::Window& window, Input& input) {
    glfwSetWindowUserPointer(window.get(), &input);
    glfwSetKeyCallback(window.get(), onKey);
    glfwSetMouseButtonCallback(window.get(), onMouseButton);
    glfwSetCursorPosCallback(window.get(), onCursor);
    glfwSetScrollCallback(window.get(), onScroll);
}

}  // namespace vkphong::viewer
