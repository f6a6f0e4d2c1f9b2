// Shared by the batch unit tests: the message of the BatchError a call throws, so a
// test states the whole message (or its key words) rather than just that it threw.
#pragma once

#include "capture/batch/batch_error.h"

#include <string>

namespace vkphong::test {

template <typename F>
std::string batchErrorOf(F&& call) {
    try {
        call();
    } catch (const batch::BatchError& e) {
        return e.what();
    }
    return "(no BatchError)";
}

}  // namespace vkphong::test
