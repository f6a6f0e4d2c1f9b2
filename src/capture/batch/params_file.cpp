#include "params_file.h"

#include "capture/batch/batch_error.h"
#include "io/input_file.h"
#include "batch_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace vkphong::batch {
namespace {

using Json = nlohmann::ordered_json;  // values apply in the order the line gives them

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line
// 1, " prefix: the line is ours to name, the column still helps.
std::string jsonMessage(const std::string& what) {
    std::string_view text = what;
    if (const std::size_t bracket = text.find("] "); text.starts_with('[') && bracket != text.npos)
        text.remove_prefix(bracket + 2);
    if (const std::size_t comma = text.find("line 1, "); comma != text.npos) text.remove_prefix(comma + 8);
    return std::string(text);
}

// The line as a JSON object. Nesting is refused while parsing (a value must be a number
// anyway), so a line of a million "[" costs nothing; a key given twice is refused since
// nlohmann would keep one of them silently.
Json parseLine(std::string_view line, const std::string& where) {
    std::set<std::string, std::less<>> keys;
    const auto check = [&](int depth, Json::parse_event_t event, Json& parsed) {
        using Event = Json::parse_event_t;
        const bool opens = event == Event::object_start || event == Event::array_start;
        if (opens && depth > 0) throw BatchError(where + ": parameter values must be numbers");
        if (event == Event::array_start) throw BatchError(where + ": expected a JSON object");
        if (event == Event::key && depth == 1 && !keys.insert(parsed.get<std::string>()).second)
            throw BatchError(where + ": " + inQuotes(parsed.get<std::string>()) + " is given twice");
        return true;
    };
    try {
        Json json = Json::parse(line, check);
        if (!json.is_object()) throw BatchError(where + ": expected a JSON object");
        return json;
    } catch (const nlohmann::json::exception& e) {
        throw BatchError(where + ": not JSON: " + jsonMessage(e.what()));
    }
}

float finiteValue(const std::string& key, const Json& value, const std::string& where) {
    // Checked in double: a value past the float range must not be cast (undefined).
    if (!value.is_number()) {
        throw BatchError(where + ": " + inQuotes(key) + " must be a finite number, not " + value.dump().substr(0, 80));
    }
    const double number = value.get<double>();  // JSON has no inf or nan: only the range is left
    if (!(std::abs(number) <= double(std::numeric_limits<float>::max())))
        throw BatchError(where + ": " + inQuotes(key) + " is out of range (at most 3.4e38 in magnitude), got " +
                         value.dump());
    return float(number);
}

FrameSpec frameOfLine(std::string_view line, const std::string& where, const std::vector<std::string>& names,
                      float defaultTime) {
    FrameSpec frame;
    frame.time = defaultTime;
    const Json object = parseLine(line, where);  // kept: items() only refers to it
    for (const auto& [key, value] : object.items()) {
        if (key == "time") {
            frame.time = finiteValue(key, value, where);
            continue;
        }
        if (const std::string unknown = unknownParameter(key, names); !unknown.empty())
            throw BatchError(where + ": " + unknown);
        frame.values.emplace_back(key, finiteValue(key, value, where));
    }
    return frame;
}

}  // namespace

std::string unknownParameter(std::string_view name, const std::vector<std::string>& names) {
    if (std::find(names.begin(), names.end(), name) != names.end()) return "";
    std::string message = std::string("no parameter ").append(inQuotes(name)).append("; the scene has ");
    if (names.empty()) return message += "none";
    for (std::size_t i = 0; i < names.size(); ++i) message.append(i ? ", " : "").append(names[i]);
    return message;
}

std::vector<FrameSpec> readParamsFile(const std::filesystem::path& path, const std::vector<std::string>& names,
                                      float defaultTime) {
    const std::string text = io::readInputFile(path);
    std::vector<FrameSpec> frames;
    std::size_t lineNumber = 0;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t newline = std::min(text.find('\n', start), text.size());
        const std::string_view line = std::string_view(text).substr(start, newline - start);
        start = newline + 1;
        ++lineNumber;
        if (isBlank(line)) continue;
        const std::string where = path.string() + ":" + std::to_string(lineNumber);
        frames.push_back(frameOfLine(line, where, names, defaultTime));
    }
    if (frames.empty()) throw BatchError(path.string() + ": no frames (every line is blank)");
    return frames;
}

}  // namespace vkphong::batch
