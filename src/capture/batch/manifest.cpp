#include "capture/batch/manifest.h"

#include "capture/batch/batch_error.h"
#include "io/input_file.h"
#include "batch_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace vkphong::batch {
namespace {

// A JSON string. A file name need not be UTF-8 on Linux; an invalid byte becomes U+FFFD
// rather than failing a frame that was rendered.
std::string jsonString(const std::string& text) {
    return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string jsonNumber(float value) { return std::isfinite(value) ? shortestText(value) : "null"; }

bool isManifestEntry(const nlohmann::json& entry) {
    const auto has = [&](const char* key, auto isKind) { return entry.contains(key) && isKind(entry[key]); };
    return entry.is_object() && has("index", [](const auto& v) { return v.is_number_unsigned(); }) &&
           has("file", [](const auto& v) { return v.is_string(); }) &&
           has("parameters", [](const auto& v) { return v.is_object(); }) &&
           has("time", [](const auto& v) { return v.is_number(); }) &&
           has("sha256", [](const auto& v) { return v.is_string(); });
}

// The entry's index and sha256; `where` (FILE:LINE) names the line when it is not an
// entry.
ListedLine listedLine(std::string_view line, const std::string& where) {
    const nlohmann::json entry = nlohmann::json::parse(line, nullptr, false);
    if (entry.is_discarded() || !isManifestEntry(entry))
        throw BatchError(where + ": not a manifest entry (an object with index, file, parameters, time and sha256)");
    return {entry["index"].get<std::size_t>(), entry["sha256"].get<std::string>(), std::string(line)};
}

// ,"depth":FILE,"depth_sha256":SHA for each extra file.
std::string extraFilesJson(const std::vector<ExtraFile>& extras) {
    std::string json;
    for (const ExtraFile& extra : extras) {
        json.append(",").append(jsonString(extra.key)).append(":").append(jsonString(extra.file));
        if (!extra.sha256.empty())
            json.append(",").append(jsonString(extra.key + "_sha256")).append(":").append(jsonString(extra.sha256));
    }
    return json;
}

}  // namespace

std::string parametersJson(const std::vector<std::pair<std::string, float>>& values) {
    std::string json = "{";
    for (const auto& [name, value] : values)
        json.append(json.size() > 1 ? "," : "").append(jsonString(name)).append(":").append(jsonNumber(value));
    return json += "}";
}

std::string manifestLine(const ManifestEntry& entry) {
    return std::string("{\"index\":")
        .append(std::to_string(entry.index))
        .append(",\"file\":")
        .append(jsonString(entry.file))
        .append(",\"parameters\":")
        .append(entry.parametersJson)
        .append(",\"time\":")
        .append(jsonNumber(entry.time))
        .append(",\"sha256\":")
        .append(jsonString(entry.sha256))
        .append(extraFilesJson(entry.extras))
        .append("}");
}

std::vector<ListedLine> manifestLines(const std::filesystem::path& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return {};
    const std::string text = io::readInputFile(path);
    std::vector<ListedLine> lines;
    std::size_t lineNumber = 0;
    // Only lines ended by a newline count: what follows the last one was cut short.
    for (std::size_t start = 0, newline; (newline = text.find('\n', start)) != text.npos; start = newline + 1) {
        const std::string_view line = std::string_view(text).substr(start, newline - start);
        ++lineNumber;
        if (isBlank(line)) continue;
        lines.push_back(listedLine(line, path.string() + ":" + std::to_string(lineNumber)));
    }
    return lines;
}

}  // namespace vkphong::batch
