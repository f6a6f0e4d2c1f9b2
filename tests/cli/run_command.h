// Runs a program with arguments and extra environment, capturing its exit status,
// stdout and stderr.
#pragma once

#include <string>
#include <vector>

namespace vkphong::test {

struct RunResult {
    int status = -1;  // exit status, or -1 if it did not exit normally
    std::string out, err;
};

// `env` entries are NAME=VALUE; they override the inherited environment.
RunResult runCommand(const std::string& program, const std::vector<std::string>& args,
                     const std::vector<std::string>& env = {});

}  // namespace vkphong::test
