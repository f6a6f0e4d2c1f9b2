// The panel's instruments section (docs/instruments.md): the image (lit, depth, IDs) and
// the term shown, draw stepping's slider with the last drawn draw's names, the probe of
// the last clicked pixel, and the scene tree.
#pragma once

#include "viewer/probe_panel.h"
#include "viewer/tree_panel.h"

#include "viewer/instrument_colors.h"
#include "viewer/view_state.h"

#include "scene/scene.h"
#include "scene/traverse.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vkphong::viewer {

struct InstrumentPanel {
    bool available = true;  // false with custom shaders: the views and the probe are off
    bool openInstruments = false, openTree = false;  // opened once on the next frame (start options)
    bool showProbe = false;                            // a new probe: the panel scrolls to it once
    std::optional<DepthRange> depth;                   // the depth view's range, when it shows
    std::optional<ProbeReport> probe;                  // the last probe
    std::vector<std::string> probeLines;
    std::optional<TreeSelection> selection;
};

// Between ImGui::Begin and End; `draws` the frame's whole list (draw stepping names the
// last one drawn), `paths` scene::nodePaths of the scene.
void instrumentSections(InstrumentPanel& panel, ViewState& view, const scene::Scene& scene,
                        std::span<const float> values, const scene::DrawList& draws,
                        const std::vector<std::string>& paths);

}  // namespace vkphong::viewer
