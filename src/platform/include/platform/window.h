// A GLFW window for Vulkan (no OpenGL context), its events and its surface. GLFW lives
// in src/platform; the viewer only translates its keys and mouse (input.cpp).
#pragma once

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace vkphong::platform {

class Window {
public:
    // Throws std::runtime_error naming the cause when there is no display.
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* get() const { return window_; }
    bool shouldClose() const;
    VkExtent2D framebufferSize() const;  // 0 x 0 while minimised
    void setTitle(const std::string& title);
    void setSize(int width, int height);
    // Runs the callbacks of pending events (GLFW's queue is the process's, so every window's).
    void pollEvents();
    // Sleeps until an event arrives or `seconds` pass, then runs the callbacks.
    void waitEvents(double seconds);

    // Instance extensions GLFW needs to make a surface.
    static std::vector<const char*> requiredInstanceExtensions();

private:
    GLFWwindow* window_ = nullptr;
};

class Surface {
public:
    Surface(VkInstance instance, const Window& window);
    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR get() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

}  // namespace vkphong::platform
