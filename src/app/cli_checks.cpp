#include "cli_checks.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace vkphong::app {

CLI::Validator integerIn(std::int64_t lo, std::int64_t hi) {
    const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
    return CLI::Validator(
        [lo, hi, range](std::string& text) -> std::string {
            std::int64_t value = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (text.empty() || error == std::errc::invalid_argument || end != text.data() + text.size())
                return text + " is not an integer";
            if (error != std::errc() || value < lo || value > hi) return text + " is not in range " + range;
            return "";
        },
        "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

CLI::Validator numberIn(double lo, double hi) {
    const auto shortest = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.17g", v);
        return std::string(text);
    };
    const std::string range = shortest(lo) + " to " + shortest(hi);
    return CLI::Validator(
        [lo, hi, range](std::string& text) -> std::string {
            double value = 0.0;
            const char* begin = text.data() + (text.starts_with('+') ? 1 : 0);  // from_chars refuses "+"
            const auto [end, error] = std::from_chars(begin, text.data() + text.size(), value);
            // NaN compares false with everything: it would pass a range test.
            if (text.empty() || error == std::errc::invalid_argument || end != text.data() + text.size() ||
                std::isnan(value))
                return text + " is not a number";
            // Out of double's range (1e400, 1e-400) is out of this range too.
            if (error != std::errc() || value < lo || value > hi) return text + " is not in range " + range;
            return "";
        },
        "NUMBER in [" + range + "]");
}

std::optional<std::string> unknownSubcommand(const CLI::App& app, const std::vector<std::string>& args) {
    const CLI::App* level = &app;
    std::string path;
    for (const std::string& word : args) {
        const auto subcommands = level->get_subcommands([](const CLI::App*) { return true; });
        if (subcommands.empty() || word.starts_with('-')) return std::nullopt;
        const CLI::App* next = nullptr;
        std::string names;
        for (const CLI::App* sub : subcommands) {
            names += (names.empty() ? "" : ", ") + sub->get_name();
            if (sub->get_name() == word) next = sub;
        }
        path += (path.empty() ? "" : " ") + word;
        if (!next) return "unknown subcommand " + path + " (subcommands: " + names + ")";
        level = next;
    }
    return std::nullopt;
}

}  // namespace vkphong::app
