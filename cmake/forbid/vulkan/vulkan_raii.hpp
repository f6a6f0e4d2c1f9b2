// Shadows the real header for the scene library: the scene layer never sees
// Vulkan or GLFW (DESIGN.md), so including this breaks the build on purpose.
#error "src/scene must not include vulkan/vulkan_raii.hpp"
