// Exit statuses (docs/cli.md): 0 success; 2 bad usage or bad input; 1 anything else;
// 3 images that differ (compare, capture --ref).
#pragma once

#include "capture/field_text.h"

#include "gpu/instance.h"

#include <functional>
#include <stdexcept>
#include <string>

namespace vkphong::capture {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitImagesDiffer = 3;

// Bad usage or input found by the app itself (exit status 2).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
    // About request fields, each shown as messages show it (field_text.h).
    UsageError(const FieldText& text) : std::runtime_error(text.str()) {}
};

// After all device objects are gone: true, having said how many, if the validation
// layer reported anything (the run then fails with status 1 and writes no output).
bool validationFailed(const gpu::Instance& instance);
// The same from the count of messages.
bool validationFailed(int validationMessages);

// What went wrong, by the class of the error: what the input was (a scene or model file
// and what it reads, a shader), the request itself (usage: options, sizes, names), or
// the device and everything else (no device, device lost, an unwritable file).
enum class ErrorKind { Scene, Shader, Usage, Device, Other };

struct ErrorReport {
    ErrorKind kind = ErrorKind::Other;
    std::string message;  // what follows "vkphong: error: "
    int status = kExitFailure;
};

// The report of the exception being handled (call inside a catch block); an exception
// that is no std::exception is rethrown. The command line and the Python module say
// the same thing about the same failure through this.
ErrorReport currentErrorReport();

// Runs `body`, turning exceptions into one "vkphong: error: ..." line on stderr
// and the exit status their class calls for.
int runReportingErrors(const std::function<int()>& body);

}  // namespace vkphong::capture
