// What is wrong with a batch as asked for (a malformed --sweep, an unknown parameter in
// --params, an output without a frame number): exit status 2, like any bad usage.
#pragma once

#include <stdexcept>

namespace vkphong::batch {

class BatchError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace vkphong::batch
