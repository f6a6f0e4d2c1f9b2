#include "compare_command.h"

#include "common_options.h"

using namespace vkphong::capture;

namespace vkphong::app {

CLI::App* addCompareCommand(CLI::App& app, CompareOptions& compare, std::filesystem::path& confine) {
    CLI::App* cmd = app.add_subcommand("compare", "Compare two PNGs' pixels: exit 0 if they agree, 3 if they differ");
    cmd->add_option("a", compare.a, "First PNG")->required();
    cmd->add_option("b", compare.b, "Second PNG")->required();
    addCompareRule(*cmd, compare.rule);
    cmd->add_option("--diff", compare.diff, "Write a heat map of the differences (black where equal) to this PNG");
    addConfineOption(*cmd, confine);
    return cmd;
}

}  // namespace vkphong::app
