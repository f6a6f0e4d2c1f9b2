#include "batch/interruption.h"

#include <atomic>
#include <csignal>

namespace vkphong::capture {
namespace {

std::atomic<bool> signalled{false};
struct sigaction previousInt, previousTerm;

void onSignal(int signal) {
    if (signalled.exchange(true)) {  // the second one: as if unhandled
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
}

}  // namespace

InterruptGuard::InterruptGuard() {
    signalled = false;
    struct sigaction action {};
    action.sa_handler = onSignal;
    action.sa_flags = SA_RESTART;  // a write in progress on any thread carries on
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previousInt);
    sigaction(SIGTERM, &action, &previousTerm);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
}

bool InterruptGuard::interrupted() { return signalled; }

}  // namespace vkphong::capture
