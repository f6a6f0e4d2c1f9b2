// Shadows the real header for the scene, import and scenefile libraries: they never see
// Vulkan or GLFW (DESIGN.md), so including this breaks the build on purpose.
#error "scene, import, scenefile and viewer_controls must not include vulkan/vulkan_raii.hpp"
