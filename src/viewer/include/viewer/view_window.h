// The viewer in a window and an instance of its own, run until it is closed; every
// device object is gone when it returns, so the validation layer has reported any leak.
#pragma once

#include "viewer/viewer.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace vkphong::viewer {

struct WindowRun {
    std::vector<uint8_t> lastFrame;  // Viewer::lastFramePng
    int validationMessages = 0;
};

// `validate` (or VKPHONG_VALIDATION) turns the validation layer on. `inputsRead` is
// called once the viewer has read every input (its shaders too), before the first frame.
WindowRun runInWindow(ViewerConfig config, scene::PosedScene scene, uint32_t width, uint32_t height, bool validate,
                      const std::function<void()>& inputsRead);

}  // namespace vkphong::viewer
