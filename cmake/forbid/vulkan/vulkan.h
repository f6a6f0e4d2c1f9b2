// Shadows the real header for each library that puts cmake/forbid first on its include
// path (scene, import, scenefile, viewer_controls, glsl, image: they never see Vulkan
// or GLFW, docs/architecture.md), so including this breaks the build on purpose; the include chain
// above the error names the file.
#error "a library that never sees Vulkan or GLFW must not include vulkan/vulkan.h"
