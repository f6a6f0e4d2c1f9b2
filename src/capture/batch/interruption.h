// SIGINT and SIGTERM during a batch (docs/cli.md, "Additions"): the handler only records the
// signal, so every write in progress finishes; the batch stops taking new frames,
// completes the ones already rendered, and exits with status 130. A second signal
// ends the process at once, as the default action would.
#pragma once

namespace vkphong::capture {

class InterruptGuard {
public:
    InterruptGuard();   // installs the handlers
    ~InterruptGuard();  // restores the previous ones
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    static bool interrupted();
};

constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it

}  // namespace vkphong::capture
