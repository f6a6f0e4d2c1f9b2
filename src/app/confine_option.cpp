#include "confine_option.h"

#include "glsl/glsl_compiler.h"
#include "io/confine.h"

#include <cstdlib>

namespace vkphong::app {

void confineInputsAsAsked(const std::filesystem::path& option) {
    std::filesystem::path folder = option;
    if (const char* env = std::getenv("VKPHONG_CONFINE"); folder.empty() && env) folder = env;
    if (folder.empty()) return;
    io::confineInputs(folder);
    io::allowBeyondConfine(glsl::builtinShaderDir());  // the include fallback, not user input
}

}  // namespace vkphong::app
