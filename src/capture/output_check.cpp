#include "capture/output_check.h"

#include "capture/errors.h"

#include "io/input_file.h"
#include "io/input_record.h"

#include <sys/stat.h>

namespace vkphong::capture {

io::OutputFile checkedOutput(const std::filesystem::path& path, const RenderOptions& options) {
    return checkedOutput(path, {options.scene, options.vert, options.frag});
}

io::OutputFile checkedOutput(const std::filesystem::path& path, std::initializer_list<std::filesystem::path> inputs) {
    for (const std::filesystem::path& input : inputs)
        if (!input.empty()) io::declareInput(input);
    io::OutputFile output(path);
    output.refuseInputs();
    return output;
}

void checkReadableOutput(const std::filesystem::path& path, Field field) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return;  // new, or a file
    throw UsageError({field, " " + path.string() + ": is " + io::kindOf(st.st_mode) +
                                 "; it must be a regular file or a new path (it is read back to resume)"});
}

}  // namespace vkphong::capture
