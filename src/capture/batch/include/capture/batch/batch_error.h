// What is wrong with a batch as asked for (a malformed --sweep, an unknown parameter in
// --params, an output without a frame number): exit status 2, like any bad usage.
#pragma once

#include "capture/field_text.h"

#include <stdexcept>

namespace vkphong::batch {

class BatchError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
    // About the request's fields, each shown as messages show it (capture/field_text.h).
    BatchError(const capture::FieldText& text) : std::runtime_error(text.str()) {}
};

}  // namespace vkphong::batch
