#include "view_message.h"

#include <algorithm>
#include <cstdarg>
#include <string>

namespace vkphong::viewer {

void viewMessage(std::FILE* out, const char* format, ...) {
    std::va_list args, copy;
    va_start(args, format);
    va_copy(copy, args);
    const int size = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    std::string line = "vkphong view: ";
    const std::size_t prefix = line.size();
    line.resize(prefix + std::size_t(std::max(size, 0)) + 1);  // vsnprintf's terminating zero, then '\n'
    std::vsnprintf(line.data() + prefix, line.size() - prefix, format, args);
    va_end(args);
    line.back() = '\n';
    std::fputs(line.c_str(), out);  // one write: a line is never split by another thread's output
    std::fflush(out);
}

}  // namespace vkphong::viewer
