#include "viewer/view_window.h"

namespace vkphong::viewer {

WindowRun runInWindow(ViewerConfig config, scene::PosedScene scene, uint32_t width, uint32_t height, bool validate,
                      const std::function<void()>& inputsRead) {
    platform::Window window(static_cast<int>(width), static_cast<int>(height), "vkphong");
    gpu::Instance instance({validate || gpu::validationRequestedByEnvironment(),
                            platform::Window::requiredInstanceExtensions()});
    WindowRun result;
    {
        Viewer viewer(instance, window, std::move(config), std::move(scene));
        inputsRead();
        viewer.run();
        result.lastFrame = viewer.lastFramePng();
    }
    result.validationMessages = instance.validationMessages();
    return result;
}

}  // namespace vkphong::viewer
