// The error a scene file or a model breaks a rule with: the message names the file and
// where in it, as the reader and importers write it.
#pragma once

#include <stdexcept>

namespace vkphong::import {

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace vkphong::import
