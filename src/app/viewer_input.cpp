#include "viewer_input.h"

#include <GLFW/glfw3.h>

#include <optional>

namespace vkphong::app {
namespace {

ViewerInput& inputOf(GLFWwindow* window) { return *static_cast<ViewerInput*>(glfwGetWindowUserPointer(window)); }

bool uiWantsMouse(const ViewerInput& in) { return in.ui && in.ui->wantsMouse(); }

std::optional<scene::Key> keyOf(int key, int mods) {
    using scene::Key;
    switch (key) {
    case GLFW_KEY_0: return Key::Digit0;
    case GLFW_KEY_1: return Key::Digit1;
    case GLFW_KEY_2: return Key::Digit2;
    case GLFW_KEY_3: return Key::Digit3;
    case GLFW_KEY_TAB: return (mods & GLFW_MOD_SHIFT) ? Key::ShiftTab : Key::Tab;
    case GLFW_KEY_LEFT_BRACKET: return Key::LeftBracket;
    case GLFW_KEY_RIGHT_BRACKET: return Key::RightBracket;
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_R: return Key::R;
    case GLFW_KEY_F1: return Key::F1;
    case GLFW_KEY_F5: return Key::F5;
    case GLFW_KEY_F12: return Key::F12;
    default: return std::nullopt;
    }
}

bool repeats(int key) {  // held arrows keep moving the joint; toggles must not flicker
    return key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT || key == GLFW_KEY_UP || key == GLFW_KEY_DOWN;
}

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
    ViewerInput& in = inputOf(window);
    if (action == GLFW_RELEASE || (action == GLFW_REPEAT && !repeats(key))) return;
    if (in.ui && in.ui->typing()) return;  // a value typed into a slider (Ctrl+click) owns the keys
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
    if (const auto k = keyOf(key, mods)) {
        const scene::KeyAction result = in.controls->handleKey(*k);
        if (result == scene::KeyAction::ResetCamera) in.camera->reset();
        else if (result != scene::KeyAction::None) in.pending = result;
    }
}

void onMouseButton(GLFWwindow* window, int button, int action, int) {
    ViewerInput& in = inputOf(window);
    const bool pressed = action == GLFW_PRESS && !uiWantsMouse(in);
    glfwGetCursorPos(window, &in.lastX, &in.lastY);
    if (button == GLFW_MOUSE_BUTTON_LEFT) in.rotating = pressed;
    if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) in.panning = pressed;
}

void onCursor(GLFWwindow* window, double x, double y) {
    ViewerInput& in = inputOf(window);
    const auto dx = static_cast<float>(x - in.lastX), dy = static_cast<float>(y - in.lastY);
    in.lastX = x;
    in.lastY = y;
    int width = 0, height = 0;
    glfwGetWindowSize(window, &width, &height);
    // Grab and turn: the scene follows the cursor, so the eye moves the other way.
    if (in.rotating) in.camera->orbit(-dx, -dy);
    if (in.panning) in.camera->pan(dx, dy, static_cast<float>(height));
}

void onScroll(GLFWwindow* window, double, double dy) {
    ViewerInput& in = inputOf(window);
    if (!uiWantsMouse(in)) in.camera->dolly(static_cast<float>(dy));
}

}  // namespace

void installInputCallbacks(const platform::Window& window, ViewerInput& input) {
    glfwSetWindowUserPointer(window.get(), &input);
    glfwSetKeyCallback(window.get(), onKey);
    glfwSetMouseButtonCallback(window.get(), onMouseButton);
    glfwSetCursorPosCallback(window.get(), onCursor);
    glfwSetScrollCallback(window.get(), onScroll);
}

}  // namespace vkphong::app
