// Shared by the batch tests: small frames, the manifest read back, and the single
// capture a batch frame must equal.
#pragma once

#include "cli_fixture.h"
#include "png_compare.h"

#include <nlohmann/json.hpp>

#include <set>

namespace vkphong::test {

inline const std::vector<std::string> kSmall{"--width", "64", "--height", "48"};
inline const std::string kAnimated = kScenes + "/robot_arm_animated.json";

class Batch : public Cli {
protected:
    // `vkphong capture SCENE ARGS... --width 64 --height 48`
    static RunResult capture(const std::string& scene, std::vector<std::string> args,
                             const std::vector<std::string>& env = {}) {
        args.insert(args.begin(), {"capture", scene});
        args.insert(args.end(), kSmall.begin(), kSmall.end());
        return vkphong(args, env);
    }

    // The manifest's lines, parsed.
    static std::vector<nlohmann::json> manifest(const fs::path& path) {
        std::vector<nlohmann::json> lines;
        std::istringstream in(readBytes(path));
        for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
        return lines;
    }

    // The PNGs in `folder`, by name; anything else there (a temporary file) fails.
    static std::set<std::string> pngsIn(const fs::path& folder, const std::set<std::string>& allowed = {}) {
        std::set<std::string> names;
        for (const auto& entry : fs::directory_iterator(folder)) {
            const std::string name = entry.path().filename().string();
            if (allowed.count(name)) continue;
            EXPECT_EQ(entry.path().extension(), ".png") << name;
            names.insert(name);
        }
        return names;
    }

    // The single capture with these --set values and --time equals `frame` in pixels.
    void expectEqualsSingle(const fs::path& frame, const std::string& scene, const std::vector<std::string>& sets,
                            const std::string& time = "0") {
        const fs::path single = dir / "single.png";
        std::vector<std::string> args{"-o", single.string(), "--time", time};
        for (const std::string& set : sets) args.insert(args.end(), {"--set", set});
        const RunResult r = capture(scene, args);
        ASSERT_EQ(r.status, 0) << r.err;
        const Image a = readPng(frame.string()), b = readPng(single.string());
        ASSERT_FALSE(a.rgba.empty()) << frame;
        EXPECT_EQ(a.rgba, b.rgba) << frame << " against capture --time " << time;
    }
};

// "%.9g" of a float: what `--set` reads back as the same float.
inline std::string exact(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", float(value));
    return text;
}

}  // namespace vkphong::test
