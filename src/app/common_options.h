// The options several subcommands share: what to render and how (capture, view), the
// --confine fence (every command that reads files), compare's rule (compare, capture --ref).
#pragma once

#include "capture/render_options.h"

#include "image/image_compare.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <vector>

namespace vkphong::app {

void addRenderOptions(CLI::App& cmd, capture::RenderOptions& o);
// A SCENE, or --frag alone (docs/cli.md, "Shader playground"), and then none of the
// options that need a scene; throws UsageError naming the option.
void checkSceneOrShader(const capture::RenderOptions& o);

// docs/limits.md, "Rendering untrusted files".
void addConfineOption(CLI::App& cmd, std::filesystem::path& folder);

// Returned, so capture can make them need --ref.
std::vector<CLI::Option*> addCompareRule(CLI::App& cmd, image::CompareRule& rule);

}  // namespace vkphong::app
