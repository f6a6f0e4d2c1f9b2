#include "cli_checks.h"

#include <charconv>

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
