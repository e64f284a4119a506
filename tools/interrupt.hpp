// Ctrl-C and kill during a long command: instead of dying mid-write, the
// command is told, finishes the files it is writing (each atomically), cleans
// up and exits 128 + signal. No truncated PNG, no temporary file left behind.
#pragma once

#include <atomic>
#include <csignal>
#include <stdexcept>
#include <thread>
#include <vector>

namespace knot::cli {

// The signals that end knot by their default action and come from outside
// its own code: Ctrl-C and kill (INT, TERM, HUP, QUIT), the user signals, the
// timers (ALRM, VTALRM, PROF), a CPU-time limit (XCPU: `ulimit -S -t`), IO,
// PWR, STKFLT and the real-time signals. Not the faults (SEGV, BUS, FPE,
// ILL, TRAP, SYS), which a blocked signal cannot stand for.
const std::vector<int>& stop_signals();

// For every command, and for a render before its InterruptGuard exists: a
// signal of stop_signals() removes the temporaries of the outputs being written
// (engine/atomic_file.hpp's remove_temporaries), then ends knot by its default
// action as before (exit status 128 + signal). A signal ignored at start stays
// ignored. Called once, first thing in main.
void remove_temporaries_on_stop_signals();
// Gives sig its default action back where the function above set it (not
// where it is ignored): SDL turns SIGINT and SIGTERM into its quit event, so
// that the player ends cleanly, only where a signal has no handler yet.
void restore_default_action(int sig);

struct Interrupted : std::runtime_error {
    explicit Interrupted(int sig) : std::runtime_error("interrupted"), signal(sig) {}
    int signal;
};

// While alive, the signals of stop_signals() are blocked in this thread and in every thread it
// starts afterwards, and a watcher thread records them. (SIGPIPE and SIGXFSZ are ignored for good
// by main: a write then fails with EPIPE or EFBIG and is reported like any write error.) A signal
// that was ignored when knot started (nohup, `cmd &` in a script) stays ignored, as shells expect:
// it is not blocked, so it is not recorded either. Create it before the first temporary file, so no
// signal can end knot by its default action while a temporary exists. A signal that arrived
// after the last check() is not lost: the destructor raises it again, and it ends knot by
// remove_temporaries_on_stop_signals' handler (exit status 128 + signal).
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    // Throws Interrupted once a signal has arrived: call it between work items.
    void check() const {
        if (const int s = signal_.load()) {
            thrown_.store(true);
            throw Interrupted(s);
        }
    }

  private:
    sigset_t set_{};
    sigset_t old_{};
    std::atomic<int> signal_{0};
    mutable std::atomic<bool> thrown_{false}; // check() has reported the signal
    std::atomic<bool> stop_{false};
    std::thread watcher_;
};

} // namespace knot::cli
