#include "process.h"

#include "run_command.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace vkphong::test {
namespace {


std::string tempPath(const char* pattern) {
    std::string path = std::string("/tmp/") + pattern + "-XXXXXX";
    const int fd = ::mkstemp(path.data());
    ::close(fd);
    return path;
}

}  // namespace

Process::Process(const std::string& program, const std::vector<std::string>& args, const std::vector<std::string>& env)
    : outPath_(tempPath("vkphong-proc-out")), errPath_(tempPath("vkphong-proc-err")) {
    pid_ = spawn(program, args, env, outPath_, errPath_);
}

Process::~Process() {
    if (pid_ > 0 && status_ == -1) {
        ::kill(pid_, SIGTERM);
        wait();
    }
    std::remove(outPath_.c_str());
    std::remove(errPath_.c_str());
}

int Process::wait() {
    int wstatus = 0;
    if (::waitpid(pid_, &wstatus, 0) == pid_) status_ = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
    return status_;
}

std::string Process::out() const { return readFile(outPath_); }
std::string Process::err() const { return readFile(errPath_); }

int Process::stop() {
    ::kill(pid_, SIGTERM);
    return wait();
}

namespace {

bool waitForText(const std::string& path, const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (readFile(path).find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

}  // namespace

bool Process::waitForOutput(const std::string& text, double seconds) const {
    return waitForText(outPath_, text, seconds);
}

bool Process::waitForError(const std::string& text, double seconds) const {
    return waitForText(errPath_, text, seconds);
}

Xvfb::Xvfb() {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
        ::close(fds[0]);
        const int devNull = ::open("/dev/null", O_RDWR);
        ::dup2(devNull, 0);
        ::dup2(devNull, 1);
        ::dup2(devNull, 2);
        const std::string fd = std::to_string(fds[1]);
        ::unsetenv("LD_PRELOAD");  // the asan preset preloads its runtime: not for the X server
        ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp",
                 static_cast<char*>(nullptr));
        std::_Exit(127);
    }
    ::close(fds[1]);
    // Xvfb writes the display number and a newline once it accepts clients.
    std::string number;
    for (char c; ::read(fds[0], &c, 1) == 1 && c != '\n';) number += c;
    display_ = ':' + number;
    ::close(fds[0]);
    if (number.empty()) throw std::runtime_error("Xvfb did not start (is the xvfb package installed?)");
}

Xvfb::~Xvfb() {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
}

}  // namespace vkphong::test
