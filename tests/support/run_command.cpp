#include "run_command.h"

#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace vkphong::test {
namespace {


std::vector<std::string> mergedEnvironment(const std::vector<std::string>& extra) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string entry(*e);
        bool overridden = false;
        for (const std::string& x : extra)
            overridden |= entry.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0;
        if (!overridden) env.push_back(entry);
    }
    env.insert(env.end(), extra.begin(), extra.end());
    return env;
}

}  // namespace

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}


pid_t spawn(const std::string& program, const std::vector<std::string>& args, const std::vector<std::string>& env,
            const std::string& outPath, const std::string& errPath) {
    std::vector<std::string> argStrings{program};
    argStrings.insert(argStrings.end(), args.begin(), args.end());
    std::vector<char*> argv, envp;
    for (std::string& a : argStrings) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> envStrings = mergedEnvironment(env);
    for (std::string& e : envStrings) envp.push_back(e.data());
    envp.push_back(nullptr);

    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(::open(outPath.c_str(), O_WRONLY | O_TRUNC), 1);
        ::dup2(::open(errPath.c_str(), O_WRONLY | O_TRUNC), 2);
        ::dup2(::open("/dev/null", O_RDONLY), 0);
        ::execve(program.c_str(), argv.data(), envp.data());
        std::_Exit(127);
    }
    return pid;
}

RunResult runCommand(const std::string& program, const std::vector<std::string>& args,
                     const std::vector<std::string>& env) {
    char outName[] = "/tmp/vkphong-cli-out-XXXXXX", errName[] = "/tmp/vkphong-cli-err-XXXXXX";
    ::close(::mkstemp(outName));
    ::close(::mkstemp(errName));
    const pid_t pid = spawn(program, args, env, outName, errName);
    int wstatus = 0;
    ::waitpid(pid, &wstatus, 0);
    RunResult result{WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1, readFile(outName), readFile(errName)};
    std::remove(outName);
    std::remove(errName);
    return result;
}

}  // namespace vkphong::test
