// Child processes (see child_process.hpp): fork, exec, pipes, poll, waitpid.
#include "tools/child_process.hpp"
#include "splines/shown_path.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace knot::cli {

namespace {

// What is kept of the child's output: its progress lines and its last words
// (a program printing for ever must not fill knot's memory).
constexpr std::size_t kKeepOut = 64 * 1024;
constexpr std::size_t kKeepErr = 4096;

bool is_executable(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
           ::access(path.c_str(), X_OK) == 0;
}

// A pipe whose ends close on exec; `nonblocking_end` (0 read, 1 write, -1
// neither) is the parent's, which never blocks so one poll loop can serve
// every pipe.
void make_pipe(int fds[2], int nonblocking_end) {
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
    if (nonblocking_end < 0) return;
    const int fd = fds[nonblocking_end];
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

long long clock_ms() {
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<long long>(t.tv_sec) * 1000 + t.tv_nsec / 1000000;
}

void sleep_ms(long ms) {
    const timespec t{0, ms * 1000 * 1000};
    ::nanosleep(&t, nullptr);
}

} // namespace

std::string find_on_path(const std::string& name) {
    const char* env = std::getenv("PATH");
    const std::string path = env != nullptr ? env : "/usr/bin:/bin";
    std::size_t start = 0;
    for (;;) {
        const std::size_t colon = path.find(':', start);
        std::string dir =
            path.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        if (dir.empty()) dir = "."; // an empty entry is the current folder, as for the shell
        const std::string candidate = dir + "/" + name;
        if (is_executable(candidate)) return candidate;
        if (colon == std::string::npos) return "";
        start = colon + 1;
    }
}

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& args,
                           int inputs) {
    // Everything the child needs is made before fork: after it, in a process
    // with threads, the child may only make async-signal-safe calls.
    std::vector<char*> argv;
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<int> src, dst; // in the child, descriptor src[i] becomes dst[i]
    int report[2] = {-1, -1};  // the child's errno when exec fails; a successful exec closes it
    auto close_all = [&] {
        for (int& fd : src)
            close_fd(fd);
        for (Input& in : inputs_)
            close_fd(in.fd);
        close_fd(out_fd_);
        close_fd(err_fd_);
        close_fd(report[0]);
        close_fd(report[1]);
    };
    try {
        for (int i = 0; i < inputs; ++i) {
            int fds[2];
            make_pipe(fds, 1);
            src.push_back(fds[0]);
            dst.push_back(i == 0 ? 0 : 2 + i);
            inputs_.push_back(Input{fds[1], {}, 0, false});
        }
        for (const int target : {1, 2}) {
            int fds[2];
            make_pipe(fds, 0);
            (target == 1 ? out_fd_ : err_fd_) = fds[0];
            src.push_back(fds[1]);
            dst.push_back(target);
        }
        make_pipe(report, -1); // read blocking: until exec or its failure
        std::vector<int> moved(src.size());

        const pid_t parent = ::getpid();
        pid_ = ::fork();
        if (pid_ < 0)
            throw std::runtime_error("cannot run " + shown_path(program) + ": " +
                                     std::strerror(errno));
        if (pid_ == 0) {
            // First every source above every target, then into place (dup2
            // clears close-on-exec on the copy).
            for (std::size_t i = 0; i < src.size(); ++i)
                moved[i] = ::fcntl(src[i], F_DUPFD_CLOEXEC, 64);
            for (std::size_t i = 0; i < src.size(); ++i)
                ::dup2(moved[i], dst[i]);
            sigset_t none;
            sigemptyset(&none);
            ::sigprocmask(SIG_SETMASK, &none,
                          nullptr); // knot blocks SIGINT & co. (tools/interrupt.hpp)
            struct sigaction dfl {};
            dfl.sa_handler = SIG_DFL;
            ::sigaction(SIGPIPE, &dfl, nullptr); // knot ignores it, and exec would keep that
            ::setpgid(0, 0);
            ::prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (::getppid() != parent) ::_exit(127); // knot died before prctl
            ::execv(program.c_str(), argv.data());
            const int e = errno;
            [[maybe_unused]] const ssize_t n = ::write(report[1], &e, sizeof e);
            ::_exit(127);
        }
        ::setpgid(pid_, pid_); // here too, so it holds whichever side runs first
        for (int& fd : src)
            close_fd(fd);
        close_fd(report[1]);
        int child_errno = 0;
        ssize_t n;
        do
            n = ::read(report[0], &child_errno, sizeof child_errno);
        while (n < 0 && errno == EINTR);
        close_fd(report[0]);
        if (n == static_cast<ssize_t>(sizeof child_errno)) {
            int st = 0;
            while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
            }
            status_ = 127;
            throw std::runtime_error("cannot run " + shown_path(program) + ": " +
                                     std::strerror(child_errno));
        }
    } catch (...) {
        close_all();
        throw;
    }
}

ChildProcess::~ChildProcess() {
    for (Input& in : inputs_)
        close_fd(in.fd);
    if (pid_ > 0 && status_ < 0) kill_group();
    close_fd(out_fd_);
    close_fd(err_fd_);
}

bool ChildProcess::exited() const {
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == pid_;
}

void ChildProcess::kill_group() {
    // The group first: programs the child started would hold its pipes open.
    // Its id is the child's, which is ours until it is waited for below.
    ::kill(-pid_, SIGKILL);
    ::kill(pid_, SIGKILL);
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : 1;
}

void ChildProcess::close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

void ChildProcess::send(int input, const std::vector<std::uint8_t>& bytes) {
    Input& in = inputs_.at(static_cast<std::size_t>(input));
    if (in.fd < 0) return; // closed or broken: the caller learns it from pump()
    if (in.at == in.bytes.size()) {
        in.bytes.clear();
        in.at = 0;
    }
    in.bytes.insert(in.bytes.end(), bytes.begin(), bytes.end());
}

std::size_t ChildProcess::queued(int input) const {
    const Input& in = inputs_.at(static_cast<std::size_t>(input));
    return in.bytes.size() - in.at;
}

void ChildProcess::close_input(int input) {
    Input& in = inputs_.at(static_cast<std::size_t>(input));
    in.close_when_done = true;
    if (in.at == in.bytes.size()) close_fd(in.fd);
}

bool ChildProcess::read_from(int& fd, std::string& into, std::size_t keep) {
    char buf[65536];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) {
        close_fd(fd); // end of file: the child closed it or exited
        return true;
    }
    if (n < 0) {
        if (errno == EAGAIN || errno == EINTR) return false;
        close_fd(fd);
        return true;
    }
    into.append(buf, static_cast<std::size_t>(n));
    if (keep > 0 && into.size() > keep) into.erase(0, into.size() - keep);
    return true;
}

// One poll round: writes what the inputs take, reads what the outputs have.
ChildProcess::Moved ChildProcess::step(int timeout_ms) {
    std::vector<pollfd> fds;
    std::vector<int> which; // index into inputs_, or -1 stdout, -2 stderr
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
        if (inputs_[i].fd >= 0 && inputs_[i].at < inputs_[i].bytes.size()) {
            fds.push_back({inputs_[i].fd, POLLOUT, 0});
            which.push_back(static_cast<int>(i));
        }
    }
    if (out_fd_ >= 0) {
        fds.push_back({out_fd_, POLLIN, 0});
        which.push_back(-1);
    }
    if (err_fd_ >= 0) {
        fds.push_back({err_fd_, POLLIN, 0});
        which.push_back(-2);
    }
    const int r = ::poll(fds.data(), fds.size(), timeout_ms);
    Moved moved;
    if (r <= 0) return moved;
    for (std::size_t k = 0; k < fds.size(); ++k) {
        if (fds[k].revents == 0) continue;
        if (which[k] == -1) {
            moved.output = read_from(out_fd_, out_, kKeepOut) || moved.output;
        } else if (which[k] == -2) {
            moved.output = read_from(err_fd_, err_, kKeepErr) || moved.output;
        } else {
            Input& in = inputs_[static_cast<std::size_t>(which[k])];
            const ssize_t n = ::write(in.fd, in.bytes.data() + in.at, in.bytes.size() - in.at);
            if (n < 0) {
                if (errno == EAGAIN || errno == EINTR) continue;
                broken_ = true; // EPIPE (SIGPIPE is ignored in knot): the reader is gone
                close_fd(in.fd);
                in.bytes.clear();
                in.at = 0;
                moved.input = true;
                continue;
            }
            in.at += static_cast<std::size_t>(n);
            if (in.at == in.bytes.size() && in.close_when_done) close_fd(in.fd);
            moved.input = true;
        }
    }
    return moved;
}

bool ChildProcess::pump(const std::function<bool()>& until, const std::function<void()>& on_wait) {
    return run(until, on_wait, true);
}

bool ChildProcess::run(const std::function<bool()>& until, const std::function<void()>& on_wait,
                       bool stop_when_broken) {
    long long last = clock_ms();
    moved_at_ = last;
    for (;;) {
        if (until()) return true;
        if (stalled_ || (broken_ && stop_when_broken)) return false;
        // Exited, yet its pipes are open (a program it started holds them):
        // what it wrote is there to read, and no input will be read again.
        if (exited()) {
            for (int i = 0; i < 64 && step(0).any(); ++i) {
            }
            return until();
        }
        const Moved moved = step(50);
        const long long now = clock_ms();
        // Only input taken is progress: what the child prints meanwhile is
        // not, for pump() (a hung program may print for ever) nor for wait(),
        // where once its input has ended it has stall_ms to exit (an ffmpeg
        // printing for ever after its stdin closed was waited on until Ctrl-C).
        if (moved.input) {
            moved_at_ = now;
        } else if (stall_ms_ > 0 && now - moved_at_ >= stall_ms_) {
            kill_group();
            stalled_ = true;
            return false;
        }
        // on_wait at least every 50 ms, whether or not bytes moved.
        if (now - last >= 50) {
            last = now;
            on_wait();
        }
    }
}

int ChildProcess::wait(const std::function<void()>& on_wait) {
    if (status_ >= 0) return status_;
    for (std::size_t i = 0; i < inputs_.size(); ++i)
        close_input(static_cast<int>(i));
    // Read to the end even when an input broke: the child's last words are its error.
    run(
        [this] {
            for (const Input& in : inputs_)
                if (in.fd >= 0) return false;
            return out_fd_ < 0 && err_fd_ < 0;
        },
        on_wait, false);
    if (status_ >= 0) return status_; // stalled: killed and waited for
    // Both outputs are at their end or the child has exited: it is exiting
    // (or has closed them and goes on, which on_wait or the stall limit,
    // counted on from the last input it took, can still interrupt).
    for (;;) {
        if (exited()) {
            ::kill(-pid_, SIGKILL); // whatever it left running in its group
            int st = 0;
            struct rusage usage {};
            pid_t r;
            while ((r = ::wait4(pid_, &st, 0, &usage)) < 0 && errno == EINTR) {
            }
            if (r != pid_) {
                status_ = 1;
                return status_;
            }
            peak_rss_kb_ = usage.ru_maxrss;
            status_ = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : 1;
            return status_;
        }
        if (stall_ms_ > 0 && clock_ms() - moved_at_ >= stall_ms_) {
            kill_group();
            stalled_ = true;
            return status_;
        }
        on_wait();
        sleep_ms(10);
    }
}

} // namespace knot::cli
