// Reading --params FILE.jsonl (internal to the batch library): one frame per non-blank
// line, a JSON object of parameter names to finite numbers, "time" the frame's clock.
#pragma once

#include "capture/batch/frame_plan.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::batch {

// "" when `name` is one of `names`, else what to say: `no parameter "gamma"; the scene
// has theta, phi` (shared by --sweep and --params, so both list the names alike).
std::string unknownParameter(std::string_view name, const std::vector<std::string>& names);

// The frames of the file in order, each with `defaultTime` unless its line sets "time"
// (their index is left 0: the plan numbers them). Errors are BatchErrors naming
// FILE:LINE; io::readInputFile's own errors pass through.
std::vector<FrameSpec> readParamsFile(const std::filesystem::path& path, const std::vector<std::string>& names,
                                      float defaultTime);

}  // namespace vkphong::batch
