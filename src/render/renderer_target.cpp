// Renderer::recordInto: a whole frame drawn straight into the caller's image (the
// viewer's swapchain image) instead of the renderer's own colour image, which would
// then be copied there. On lavapipe that copy is a single-threaded memcpy of the whole
// image on the queue thread, on every frame's critical path (docs/performance.md).
#include "render/renderer.h"

namespace vkphong::render {

bool Renderer::canRecordInto(const ColorTarget& target) const {
    return target.format == colorFormat_ && target.extent.width == extent_.width &&
           target.extent.height == extent_.height && !screen_ && !noScene_;
}

void Renderer::recordInto(VkCommandBuffer cmd, uint32_t slot, const scene::DrawList& draws,
                          const shader::FrameUniforms& frame, const ColorTarget& target) {
    if (!canRecordInto(target)) throw std::logic_error("Renderer::recordInto: a target it cannot draw into");
    target_ = target;
    try {
        record(cmd, slot, draws, frame);
    } catch (...) {
        target_.reset();
        throw;
    }
    target_.reset();
}

}  // namespace vkphong::render
