// A program running in the background for the length of a test: started with its
// output going to files, stopped (SIGTERM, then waited for) when the object dies.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace vkphong::test {

class Process {
public:
    Process(const std::string& program, const std::vector<std::string>& args,
            const std::vector<std::string>& env = {});
    ~Process();
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    int wait();                  // exit status, or -1 if killed by a signal
    int stop();                  // SIGTERM, then wait()
    std::string out() const;     // what it has written to stdout so far
    std::string err() const;
    // Polls stdout until it contains `text` or `seconds` pass; true if it appeared.
    bool waitForOutput(const std::string& text, double seconds) const;
    bool waitForError(const std::string& text, double seconds) const;  // the same on stderr

private:
    pid_t pid_ = -1;
    int status_ = -1;
    std::string outPath_, errPath_;
};

// An X server of its own on a free display (Xvfb -displayfd), for viewer tests.
class Xvfb {
public:
    Xvfb();
    ~Xvfb();
    const std::string& display() const { return display_; }  // ":N"

private:
    pid_t pid_ = -1;
    std::string display_;
};

}  // namespace vkphong::test
