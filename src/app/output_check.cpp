#include "output_check.h"

#include "errors.h"

namespace vkphong::app {

io::OutputFile checkedOutput(const std::filesystem::path& path, const RenderOptions& options) {
    return checkedOutput(path, {options.scene, options.vert, options.frag});
}

io::OutputFile checkedOutput(const std::filesystem::path& path, std::initializer_list<std::filesystem::path> inputs) {
    io::OutputFile output(path);
    if (output.kind() != io::OutputFile::Kind::Replace) return output;
    for (const std::filesystem::path& input : inputs) {
        std::error_code ec;
        if (!input.empty() && std::filesystem::equivalent(output.target(), input, ec))
            throw UsageError(path.string() + ": is an input of this command (" + input.string() +
                             "); refusing to write over it");
    }
    return output;
}

}  // namespace vkphong::app
