#include "platform/window.h"

#include "gpu/check.h"

#include <GLFW/glfw3.h>

#include <stdexcept>

namespace vkphong::platform {
namespace {

std::string glfwErrorText() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

}  // namespace

Window::Window(int width, int height, const std::string& title) {
    if (!glfwInit()) throw std::runtime_error("cannot open a window: " + glfwErrorText() + " (is DISPLAY set?)");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string error = glfwErrorText();
        glfwTerminate();
        throw std::runtime_error("cannot open a window: " + error);
    }
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

VkExtent2D Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

void Window::pollEvents() { glfwPollEvents(); }

void Window::waitEvents(double seconds) { glfwWaitEventsTimeout(seconds); }

std::vector<const char*> Window::requiredInstanceExtensions() {
    if (!glfwInit()) throw std::runtime_error("cannot open a window: " + glfwErrorText() + " (is DISPLAY set?)");
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw std::runtime_error("GLFW found no Vulkan surface support: " + glfwErrorText());
    return {names, names + count};
}

Surface::Surface(VkInstance instance, const Window& window) : instance_(instance) {
    VK_CHECK(glfwCreateWindowSurface(instance, window.get(), nullptr, &surface_));
}

Surface::~Surface() { vkDestroySurfaceKHR(instance_, surface_, nullptr); }

}  // namespace vkphong::platform
