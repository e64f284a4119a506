// The signal watcher of InterruptGuard (see interrupt.hpp).
#include "tools/interrupt.hpp"

#include <ctime>
#include <pthread.h>

namespace knot::cli {

InterruptGuard::InterruptGuard() {
    sigemptyset(&set_);
    for (const int sig : kStopSignals) {
        // Linux queues a blocked signal even when its action is "ignore", and
        // sigtimedwait would then take it: leave ignored signals alone.
        struct sigaction old {};
        if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaddset(&set_, sig);
    }
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
    watcher_ = std::thread([this] {
        // A short timed wait, so the destructor can stop the watcher without
        // sending it a signal of its own.
        const timespec tick{0, 20 * 1000 * 1000};
        while (!stop_.load()) {
            const int s = sigtimedwait(&set_, nullptr, &tick);
            if (s > 0) signal_.store(s);
        }
    });
}

InterruptGuard::~InterruptGuard() {
    stop_.store(true);
    watcher_.join();
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

} // namespace knot::cli
