// Child processes: the one place in knot that forks, execs, makes pipes and
// waits (ffmpeg behind `knot render --video`; knot itself in `knot bench`). The child's input
// pipes are fed from queues and its stdout and stderr are read into memory, in
// one poll loop, so neither side can block the other and nothing the child
// prints reaches the terminal.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace knot::cli {

// The full path of the executable `name` in a folder of $PATH, or "" when
// there is none.
std::string find_on_path(const std::string& name);

class ChildProcess {
  public:
    // Starts `program` (a path) with argv `args` (args[0] is its name) and
    // `inputs` input pipes: the child's stdin, then its descriptors 3, 4, ...
    // The child runs in its own process group (a Ctrl-C in the terminal goes
    // to knot, which decides what happens to it), with no signal blocked,
    // SIGPIPE at its default, and dies with knot. Throws std::runtime_error
    // "cannot run PROGRAM: reason" when it cannot be started.
    ChildProcess(const std::string& program, const std::vector<std::string>& args, int inputs);
    // A child still running is killed (SIGKILL) and waited for.
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    // Queues bytes for input i (0: stdin, 1: descriptor 3, ...).
    void send(int input, const std::vector<std::uint8_t>& bytes);
    std::size_t queued(int input) const;
    // Closes input i as soon as its queue is written.
    void close_input(int input);

    // Moves bytes (queued input out, stdout and stderr in) until `until()` is
    // true; returns false instead once the child has stopped reading an input
    // that still has bytes queued (it exited or closed it). on_wait runs about
    // every 50 ms while nothing moves, and may throw to give up.
    bool pump(const std::function<bool()>& until, const std::function<void()>& on_wait);
    // Closes every input, reads to the end and waits for the child: its exit
    // status, or 128 + the signal that killed it. Once the child has exited,
    // what is left of its process group (a program it started in the
    // background, holding its pipes open) is killed rather than waited for.
    int wait(const std::function<void()>& on_wait);

    // A child that stops moving is given up: once it has taken no byte of
    // input for `ms` milliseconds, while pump() waits on it or wait() waits
    // for it to exit (whatever it prints: a program printing for ever after
    // its input ended, as a broken ffmpeg may, is not waited on for ever),
    // its process group is killed (SIGKILL), stalled() is true, pump()
    // returns false and wait() 128 + 9. 0 (the default) waits for ever
    // (on_wait can still give up).
    void set_stall_limit(long long ms) { stall_ms_ = ms; }
    bool stalled() const { return stalled_; }
    // True once an input's reader went away with bytes still queued for it.
    bool input_broken() const { return broken_; }

    // The child's peak resident memory in KiB, once waited for.
    long peak_rss_kb() const { return peak_rss_kb_; }

    // What the child wrote so far (only the last 64 KiB of stdout and 4 KiB
    // of stderr are kept).
    std::string& out() { return out_; }
    const std::string& err() const { return err_; }

  private:
    struct Input {
        int fd = -1;
        std::vector<std::uint8_t> bytes;
        std::size_t at = 0;
        bool close_when_done = false;
    };
    bool run(const std::function<bool()>& until, const std::function<void()>& on_wait,
             bool stop_when_broken);
    struct Moved {
        bool input = false;  // a byte written to an input, or one broke
        bool output = false; // a byte read from stdout or stderr, or one ended
        bool any() const { return input || output; }
    };
    Moved step(int timeout_ms);
    bool read_from(int& fd, std::string& into, std::size_t keep);
    bool exited() const; // the child has exited (not yet waited for)
    void kill_group();   // SIGKILL to the child's process group, then waited for
    void close_fd(int& fd);

    pid_t pid_ = -1;
    std::vector<Input> inputs_;
    int out_fd_ = -1, err_fd_ = -1;
    std::string out_, err_;
    bool broken_ = false; // an input's reader went away with bytes queued
    long long stall_ms_ = 0;
    long long moved_at_ = 0; // when the child last took input (CLOCK_MONOTONIC, ms)
    bool stalled_ = false;
    int status_ = -1; // set once waited for
    long peak_rss_kb_ = 0;
};

} // namespace knot::cli
