#include "viewer/instrument_panel.h"

#include "scene/draw_names.h"

#include <imgui.h>

namespace vkphong::viewer {
namespace {

void imageCombos(ViewState& view) {
    if (ImGui::BeginCombo("image (V)", viewModeName(view.image))) {
        for (const ViewMode m : {ViewMode::Color, ViewMode::Depth, ViewMode::Ids})
            if (ImGui::Selectable(viewModeName(m), m == view.image)) view.image = m;
        ImGui::EndCombo();
    }
    if (ImGui::BeginCombo("term (T)", render::termName(view.term))) {
        for (std::uint32_t t = 0; t < 5; ++t) {
            const auto term = static_cast<render::Term>(t);
            if (ImGui::Selectable(render::termName(term), term == view.term)) view.term = term;
        }
        ImGui::EndCombo();
    }
}

// "draw the first k draws": k = 0..N, N all of them; the last one drawn is outlined.
void drawStepping(ViewState& view, const scene::Scene& scene, const scene::DrawList& draws,
                  const std::vector<std::string>& paths) {
    int k = int(view.drawLimit.value_or(draws.size()));
    if (ImGui::SliderInt("draw the first k draws (, .)", &k, 0, int(draws.size())))
        view.drawLimit = std::size_t(k) >= draws.size() ? std::nullopt : std::optional(std::size_t(k));
    if (!view.drawLimit || *view.drawLimit == 0 || *view.drawLimit > draws.size()) return;
    const scene::DrawNames names = scene::drawNames(scene, paths, draws[*view.drawLimit - 1]);
    ImGui::TextWrapped("draw %zu (outlined): %s, geometry %u, mesh %s, material %s", *view.drawLimit - 1,
                       names.node.c_str(), names.geometry, names.mesh.c_str(), names.material.c_str());
}

}  // namespace

void instrumentSections(InstrumentPanel& panel, ViewState& view, const scene::Scene& scene,
                        std::span<const float> values, const scene::DrawList& draws,
                        const std::vector<std::string>& paths) {
    if (panel.openInstruments) ImGui::SetNextItemOpen(true);
    panel.openInstruments = false;
    if (ImGui::CollapsingHeader("instruments")) {
        if (!panel.available) ImGui::TextDisabled("depth, IDs and the probe need the built-in shaders (no --vert/--frag)");
        imageCombos(view);
        if (panel.depth) ImGui::Text("depth: white at %.4g, black at %.4g (eye z)", double(panel.depth->near), double(panel.depth->far));
        drawStepping(view, scene, draws, paths);
        ImGui::Separator();
        if (panel.showProbe) ImGui::SetScrollHereY(0.0f);
        panel.showProbe = false;
        if (panel.probe) probeSection(*panel.probe, panel.probeLines);
        else ImGui::TextDisabled("click a pixel (no drag): the probe of its equation");
    }
    if (panel.openTree) ImGui::SetNextItemOpen(true);
    panel.openTree = false;
    if (ImGui::CollapsingHeader("scene tree")) treeSection(scene, values, panel.selection);
}

}  // namespace vkphong::viewer
