// Scene documents for the loader tests: a valid scene around a given root node, and
// the loader's message for a document or a file ("(accepted)" when it loads).
#pragma once

#include "scenefile/loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace vkphong::test {

// A valid document around `root`, with `extra` top-level fields spliced in.
inline std::string withRoot(const std::string& root, const std::string& extra = "") {
    return R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "parameters": {"h1": {"value": 1}, "theta": {"value": 30, "min": -90, "max": 90}},
      "materials": {"red": {"kd": [1, 0, 0]}},)" +
           extra + R"("root": )" + root + "}";
}

// `text` with the first `from` replaced by `to`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The message parsing `json` as "x.json" gives.
inline std::string errorOf(const std::string& json) {
    try {
        (void)scenefile::parseScene(json, "x.json");
    } catch (const import::SceneError& e) {
        return e.what();
    }
    return "(accepted)";
}

// The message loading `file` gives.
inline std::string loadErrorOf(const std::filesystem::path& file) {
    try {
        (void)scenefile::loadScene(file);
    } catch (const import::SceneError& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace vkphong::test
