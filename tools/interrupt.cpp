// The signal watcher of InterruptGuard (see interrupt.hpp).
#include "tools/interrupt.hpp"

#include "engine/atomic_file.hpp"

#include <cstdio>
#include <ctime>
#include <pthread.h>
#include <unistd.h>

namespace knot::cli {

namespace {

pid_t knot_pid = 0;

// A child between fork and exec (tools/child_process.cpp) runs this too: the
// temporaries are the parent's, so the child leaves them alone.
extern "C" void remove_temporaries_and_stop(int sig) {
    if (::getpid() == knot_pid) remove_temporaries();
    ::signal(sig, SIG_DFL);
    ::raise(sig); // blocked until this handler returns, then the default action
}

} // namespace

const std::vector<int>& stop_signals() {
    static const std::vector<int> signals = [] {
        std::vector<int> s = {SIGINT,    SIGTERM, SIGHUP,  SIGQUIT, SIGUSR1, SIGUSR2,  SIGALRM,
                              SIGVTALRM, SIGPROF, SIGXCPU, SIGIO,   SIGPWR,  SIGSTKFLT};
        for (int rt = SIGRTMIN; rt <= SIGRTMAX; ++rt) // glibc keeps those below SIGRTMIN
            s.push_back(rt);
        return s;
    }();
    return signals;
}

void remove_temporaries_on_stop_signals() {
    knot_pid = ::getpid();
    for (const int sig : stop_signals()) {
        struct sigaction old {};
        if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        struct sigaction act {};
        act.sa_handler = remove_temporaries_and_stop;
        sigemptyset(&act.sa_mask);
        sigaction(sig, &act, nullptr);
    }
}

void restore_default_action(int sig) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == remove_temporaries_and_stop)
        ::signal(sig, SIG_DFL);
}

InterruptGuard::InterruptGuard() {
    sigemptyset(&set_);
    for (const int sig : stop_signals()) {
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
    // Taken by the watcher after the command's last check(): the command
    // finished its work, but it was asked to stop, and must not exit 0.
    if (const int s = signal_.load(); s != 0 && !thrown_.load()) {
        std::fflush(stdout); // the summary printed so far is not lost with knot
        if (sigismember(&old_, s) == 1)
            ::kill(::getpid(), s); // blocked here still: an enclosing guard's watcher takes it
        else
            ::raise(s);
    }
}

} // namespace knot::cli
