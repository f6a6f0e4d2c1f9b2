// Runs a program with arguments and extra environment, capturing its exit status,
// stdout and stderr.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace vkphong::test {

struct RunResult {
    int status = -1;  // exit status, or -1 if it did not exit normally
    std::string out, err;
};

// The whole file as text ("" if it cannot be read).
std::string readFile(const std::string& path);

// Starts `program` with stdin from /dev/null and stdout/stderr into the given files.
// `env` entries are NAME=VALUE; they override the inherited environment.
pid_t spawn(const std::string& program, const std::vector<std::string>& args, const std::vector<std::string>& env,
            const std::string& outPath, const std::string& errPath);

// Runs `program` to completion (see spawn for `env`).
RunResult runCommand(const std::string& program, const std::vector<std::string>& args,
                     const std::vector<std::string>& env = {});

}  // namespace vkphong::test
