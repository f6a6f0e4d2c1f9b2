// The Viewer's instruments (docs/instruments.md): the depth and ID views and the
// outlines through InstrumentView, a click's pick (the instrument texel under it) and
// probe (Renderer::recordProbe) after the frame's record(), each read after its fence.
#include "viewer/viewer.h"

#include "view_message.h"

#include "scene/camera_fit.h"
#include "viewer/tree_text.h"

#include <glm/glm.hpp>

#include <algorithm>

namespace vkphong::viewer {

// The instrument pass draws with its own builds of the built-in shaders: a user's --vert
// may move vertices, and then its IDs would not be the image's.
bool Viewer::instrumentsAllowed() const { return !config_.shaders.custom && !config_.noScene; }

void Viewer::takeProbeRequest() {
    std::optional<glm::uvec2> at;
    if (takeRequest(Request::Probe)) at = glm::uvec2(glm::max(glm::dvec2(input_.pressX, input_.pressY), glm::dvec2(0.0)));
    if (config_.probe && presented_ == 1) at = config_.probe;  // --probe: once the first frame is up
    if (!at) return;
    if (!renderer_.hasInstruments()) {
        note_ = "probe: needs the built-in shaders (no --vert/--frag)";
        return;
    }
    const VkExtent2D extent = renderer_.extent();
    pickPending_ = glm::min(*at, glm::uvec2(extent.width - 1, extent.height - 1));
    probePending_.reset();
}

InstrumentOverlay Viewer::overlayFor(const render::PreparedFrame& frame) {
    InstrumentOverlay overlay;
    overlay.view = view_.image;
    if (view_.panelVisible && view_.drawLimit && *view_.drawLimit > 0) overlay.outline = uint32_t(*view_.drawLimit);
    if (view_.panelVisible && instrumentPanel_.selection) {
        const scene::Node* node = nodeAt(scene_.root, instrumentPanel_.selection->path);
        const auto [begin, end] = node ? drawRange(frame.draws, instrumentPanel_.selection->node, subtreeSize(*node))
                                       : std::pair<std::size_t, std::size_t>{0, 0};
        overlay.highlightFirst = uint32_t(begin + 1);
        overlay.highlightEnd = uint32_t(end + 1);
    }
    instrumentPanel_.depth.reset();
    if (overlay.view != ViewMode::Depth) {
        depthAnnounced_ = false;
        return overlay;
    }
    // The drawn bounds along the view axis: [near, far] of a lecture scene (0.1, 100)
    // would show every object nearly white.
    const scene::Camera& camera = camera_.camera();
    const std::optional<scene::BoundingSphere> bounds = scene::drawnBounds(scene_, controls_.parameterValues());
    const glm::vec3 forward = glm::normalize(camera.center - camera.eye);
    overlay.depth = bounds ? depthRange(glm::dot(bounds->center - camera.eye, forward), bounds->radius, camera.near, camera.far)
                           : depthRange(std::nullopt, 0.0f, camera.near, camera.far);
    instrumentPanel_.depth = overlay.depth;
    if (!depthAnnounced_)
        viewMessage(config_.info, "depth view: white at eye depth %.6g, black at %.6g", double(overlay.depth.near),
                    double(overlay.depth.far));
    depthAnnounced_ = true;
    return overlay;
}

std::pair<VkImage, VkFormat> Viewer::recordInstruments(const Presenter::Frame& frame,
                                                       const render::PreparedFrame& prepared,
                                                       const InstrumentOverlay& overlay) {
    if (!renderer_.hasInstruments()) return {renderer_.colorImage(), renderer_.colorFormat()};
    if (!instrumentView_) instrumentView_.emplace(device_, renderer_.colorFormat());
    if (pickPending_) instrumentView_->recordPick(frame.cmd, renderer_.instrumentImage(), *pickPending_);
    else if (probePending_)
        renderer_.recordProbe(frame.cmd, frame.slot, prepared.draws, prepared.uniforms, probePending_->target);
    if (overlay.empty()) return {renderer_.colorImage(), renderer_.colorFormat()};
    instrumentView_->record(frame.cmd, renderer_.colorImage(), renderer_.instrumentImage(), renderer_.instrumentView(),
                            renderer_.extent(), overlay);
    return {instrumentView_->image(), instrumentView_->format()};
}

// After the frame's submission: the pick names the draw and gives the probe its target
// for the next frame; the probe's result is reported. Clicks are rare: waiting is fine.
void Viewer::finishInstruments(const render::PreparedFrame& prepared) {
    if (!pickPending_ && !probePending_) return;
    waitForGpu();
    ProbeReport report;
    report.lights = prepared.uniforms.counts.x;
    report.encoding = renderer_.encoding();
    if (pickPending_) {
        const glm::uvec2 texel = instrumentView_->picked();
        report.pixel = *pickPending_;
        pickPending_.reset();
        if (texel.x == 0 || texel.x > prepared.draws.size()) return reportProbe(report);  // the background
        const render::ProbeTarget target{texel.x - 1, {int32_t(report.pixel.x), int32_t(report.pixel.y)}, texel.y};
        probePending_ = PendingProbe{report.pixel, target,
                                     scene::drawNames(scene_, nodePaths_, prepared.draws[texel.x - 1])};
        return;
    }
    report.pixel = probePending_->pixel;
    report.draw = probePending_->names;
    report.probe = renderer_.probeResult();
    probePending_.reset();
    if (report.probe.target.z != 1) {
        // The frame moved between the pick and the probe (an orbit, the clock): try again.
        note_ = "probe: the image changed under the pixel; click again";
        viewMessage(config_.info, "%s", note_.c_str());
        return;
    }
    reportProbe(report);
}

void Viewer::reportProbe(ProbeReport report) {
    std::vector<std::string> lines = probeLines(report);
    if (report.draw && config_.shading.interpolation == render::Interpolation::Gouraud)
        lines.push_back("  (gouraud: the pixel's colour is interpolated from the vertices; these terms are at the pixel)");
    if (report.draw && config_.samples > 1)
        lines.push_back("  (--samples > 1: the pixel is resolved from samples; the terms are at its centre)");
    for (const std::string& line : lines) viewMessage(config_.info, "%s", line.c_str());
    instrumentPanel_.probe = std::move(report);
    instrumentPanel_.probeLines = std::move(lines);
    instrumentPanel_.openInstruments = true;
    instrumentPanel_.showProbe = true;
}

void Viewer::drawInstrumentPanel() {
    instrumentSections(instrumentPanel_, view_, scene_, controls_.parameterValues(), lastDraws_, nodePaths_);
}

}  // namespace vkphong::viewer
