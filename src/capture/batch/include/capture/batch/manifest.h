// The batch manifest (docs/cli.md, "Additions"): one JSON line per finished frame, appended,
// with `index`, `file`, `parameters` (name to value), `time` and the file's `sha256`.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::batch {

// A file a frame writes beside its image: --output-depth's, --output-ids' and the legend.
struct ExtraFile {
    std::string key;     // "depth", "ids", "legend"
    std::string file;
    std::string sha256;  // listed as KEY_sha256 unless empty
};

struct ManifestEntry {
    std::size_t index = 0;
    std::string file;
    std::string parametersJson;  // an object, already JSON: {"theta":30,"phi":0}
    float time = 0.0f;
    std::string sha256;          // lowercase hex
    std::vector<ExtraFile> extras;
};

// The `parameters` object of a frame's values, in their order, floats in their shortest
// round-trip form: {"theta":30,"phi":0.1} (nlohmann would print 0.1f as 0.10000000149011612).
std::string parametersJson(const std::vector<std::pair<std::string, float>>& values);

// {"index":7,"file":"out/0007.png","parameters":{...},"time":0.25,"sha256":"..."}
// with floats in their shortest round-trip form, then each extra file as
// "depth":"d/0007.png","depth_sha256":"..."; no newline.
std::string manifestLine(const ManifestEntry& entry);

// A line of an existing manifest: the frame it lists, the sha256 it gives, its text
// (without the newline).
struct ListedLine {
    std::size_t index = 0;
    std::string sha256;
    std::string text;
};

// The lines of an existing manifest (none if the file does not exist), in file order.
// A line cut short by a kill (the last one, without its newline) is ignored; any other
// line that is not a manifest entry is a BatchError naming FILE:LINE.
std::vector<ListedLine> manifestLines(const std::filesystem::path& path);

}  // namespace vkphong::batch
