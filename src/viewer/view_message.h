// The viewer's progress lines on its info stream: "vkphong view: <printf text>\n",
// flushed, so benches and tests read each line as it happens.
#pragma once

#include <cstdio>

namespace vkphong::viewer {

void viewMessage(std::FILE* out, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace vkphong::viewer
