// Output files (see atomic_file.hpp for the rules and why).
#include "engine/atomic_file.hpp"
#include "splines/shown_path.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace knot {

std::string shown_output(const std::string& path) {
    return path == "-" ? "stdout" : shown_path(path);
}

std::string folder_blocker(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path p(dir);
    while (!p.empty() && !p.has_filename() && p != p.root_path())
        p = p.parent_path(); // "shots/" is "shots"
    const std::string named = p.string();
    const auto who = [&](const fs::path& at) {
        return at.string() == named ? std::string("it is") : shown_path(at.string()) + " is";
    };
    fs::path loop; // the last path found inside a loop of symlinks, going up
    for (; !p.empty(); p = p.parent_path()) {
        const fs::file_status st = fs::status(p, ec);
        if (ec == std::errc::too_many_symbolic_link_levels) {
            loop = p;
            if (p == p.parent_path()) break;
            continue;
        }
        if (!loop.empty()) return who(loop) + " a symlink loop";
        if (fs::exists(st))
            return fs::is_directory(st) ? std::string() : who(p) + " a file, not a folder";
        if (fs::is_symlink(fs::symlink_status(p, ec)))
            return who(p) + " a symlink to nothing (" +
                   shown_path(fs::read_symlink(p, ec).string()) + ")";
        if (p == p.parent_path()) break;
    }
    return loop.empty() ? std::string() : who(loop) + " a symlink loop";
}

void make_folder(const std::string& dir) {
    if (const std::string why = folder_blocker(dir); !why.empty())
        throw std::runtime_error("cannot write " + shown_path(dir) + ": " + why);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot write " + shown_path(dir) + ": " + ec.message());
}

namespace {

// The permission bits a new file gets: read once, before any thread runs,
// because umask() can only be read by setting it.
const mode_t kUmask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
}();

std::runtime_error error(const std::string& path, const std::string& reason) {
    return std::runtime_error("cannot write " + shown_output(path) + ": " + reason);
}

// How one path is written.
struct Plan {
    enum class Kind { to_stdout, direct, temp } kind = Kind::temp;
    std::string target; // direct: the path opened; temp: the path renamed over
    bool keep_mode = false;
    mode_t mode = 0;
    bool regular = true;
    bool fifo = false;    // direct only
    bool copy_in = false; // temp only: at commit copied into target, not renamed over it
};

std::string folder_of(const std::string& path) {
    const std::string parent = std::filesystem::path(path).parent_path().string();
    return parent.empty() ? "." : parent;
}

} // namespace

std::string dangling_target(const std::string& link) {
    std::string path = link;
    for (int hops = 0; hops < 40; ++hops) {
        std::vector<char> buf(PATH_MAX);
        const ssize_t n = ::readlink(path.c_str(), buf.data(), buf.size());
        if (n < 0 || static_cast<std::size_t>(n) >= buf.size())
            throw error(link, std::strerror(n < 0 ? errno : ENAMETOOLONG));
        std::string next(buf.data(), static_cast<std::size_t>(n));
        if (next[0] != '/') next = folder_of(path) + "/" + next;
        struct stat st {};
        if (::lstat(next.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return next;
        path = next;
    }
    throw error(link, std::strerror(ELOOP));
}

namespace {

Plan plan_for(const std::string& path) {
    Plan p;
    if (path.empty()) throw error("''", "an empty file name");
    if (path == "-") {
        p.kind = Plan::Kind::to_stdout;
        p.regular = false;
        return p;
    }
    p.target = path;
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno != ENOENT) throw error(path, std::strerror(errno));
        return p; // nothing there: a new file by rename
    }
    const bool link = S_ISLNK(st.st_mode);
    if (link && ::stat(path.c_str(), &st) != 0) {
        if (errno != ENOENT) throw error(path, std::strerror(errno));
        // A link to nothing yet: the file it names is made by a temporary beside it.
        p.target = dangling_target(path);
        return p;
    }
    if (S_ISDIR(st.st_mode)) throw error(path, std::strerror(EISDIR));
    if (!S_ISREG(st.st_mode)) {
        p.kind = Plan::Kind::direct; // a device, FIFO or socket: never replaced
        p.regular = false;
        p.fifo = S_ISFIFO(st.st_mode);
        return p;
    }
    // A file the user may not write (chmod a-w) is protected, not replaced by
    // a rename, which only needs the folder to be writable. access() lets
    // root write anything, so a file no one may write is refused by its mode.
    if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
        throw error(path, "the file is read-only (no write permission for anyone)");
    if (::access(path.c_str(), W_OK) != 0) throw error(path, std::strerror(errno));
    // A rename would split a file with other hard links from its other
    // names: the temporary is copied into it instead.
    p.copy_in = st.st_nlink > 1;
    if (link) {
        // The temporary goes beside the link's target and replaces it; the link stays.
        char* resolved = ::realpath(path.c_str(), nullptr);
        if (resolved == nullptr) throw error(path, std::strerror(errno));
        p.target = resolved;
        std::free(resolved);
    }
    p.keep_mode = !p.copy_in;
    p.mode = st.st_mode & 07777;
    return p;
}

// The temporaries that exist now, for remove_temporaries(): one slot each,
// holding the name's characters (owned by the OutputFile) or nothing. More
// at once than the slots (export-rocket holds 90) go unlisted, not refused.
constexpr std::size_t kTempSlots = 512;
std::atomic<const char*> temp_slots[kTempSlots];
static_assert(std::atomic<const char*>::is_always_lock_free, "a signal handler reads the slots");

std::size_t list_temp(const char* name) {
    for (std::size_t i = 0; i < kTempSlots; ++i) {
        const char* empty = nullptr;
        if (temp_slots[i].compare_exchange_strong(empty, name)) return i;
    }
    return kTempSlots;
}

std::string temp_name(const std::string& target) {
    static std::atomic<unsigned long> counter{0};
    return folder_of(target) + "/.knot-" + std::to_string(static_cast<long>(::getpid())) + "-" +
           std::to_string(counter.fetch_add(1)) + ".tmp";
}

// Why no temporary could be made beside target: the folder's own fault
// (missing, not writable, on a read-only file system) in plain words;
// otherwise what failed, for a folder that refuses new files by its nature
// (/proc/self: "No such file or directory" alone would be untrue of an
// output that is there).
std::string temp_failure(const std::string& target, int err) {
    if (::access(folder_of(target).c_str(), W_OK | X_OK) != 0 &&
        (errno == ENOENT || errno == ENOTDIR || errno == EACCES || errno == EROFS))
        return std::strerror(errno);
    return std::string("cannot create a temporary file beside it (") + std::strerror(err) + ")";
}

// Creates target's temporary (its name into `name`, which must stay as it is
// while listed) and lists it for remove_temporaries(); returns the descriptor
// and sets slot, or throws error(path, ...). Every signal is blocked from the
// file's creation to its listing: a handler that ran in between would find
// the file unlisted and leave it behind. A signal that comes meanwhile waits,
// and is handled once the file is listed.
int create_temp(const std::string& path, const std::string& target, std::string& name,
                std::size_t& slot) {
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &old);
    int fd;
    for (;;) {
        name = temp_name(target);
        fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST) break;
    }
    const int err = errno;
    if (fd >= 0) {
        if (detail::temp_window_hook != nullptr) detail::temp_window_hook();
        slot = list_temp(name.c_str());
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (fd < 0) {
        name.clear();
        throw error(path, temp_failure(target, err));
    }
    return fd;
}

// A FIFO opened for writing blocks until a reader opens it, where no signal
// check can run: it is tried without blocking until a reader is there.
int open_fifo(const std::string& path, const std::function<void()>& on_wait) {
    int fd;
    while ((fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NONBLOCK)) < 0 && errno == ENXIO) {
        ::poll(nullptr, 0, 50);
        on_wait();
    }
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return fd;
}

} // namespace

OutputFile::OutputFile(const std::string& path, std::function<void()> wait)
    : on_wait(std::move(wait)), path_(path) {
    const Plan p = plan_for(path);
    target_ = p.target;
    regular_ = p.regular;
    copy_in_ = p.copy_in;
    switch (p.kind) {
    case Plan::Kind::to_stdout:
        is_stdout_ = true;
        fd_ = STDOUT_FILENO;
        std::fflush(stdout); // whatever stdio holds goes first
        return;
    case Plan::Kind::direct:
        fd_ = p.fifo && on_wait ? open_fifo(p.target, on_wait)
                                : ::open(p.target.c_str(), O_WRONLY | O_CLOEXEC, 0666);
        if (fd_ < 0) throw error(path_, std::strerror(errno));
        return;
    case Plan::Kind::temp:
        try {
            fd_ = create_temp(path_, p.target, temp_, slot_);
        } catch (const std::runtime_error&) {
            if (!p.copy_in) throw;
            // Copied in at commit, the temporary may be anywhere: a folder
            // that refuses new files may hold a file the user may write.
            std::error_code ec;
            std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
            if (ec) tmp = "/tmp";
            fd_ = create_temp(path_, (tmp / "knot").string(), temp_, slot_);
        }
        // A file that was there keeps its mode; a new one gets 0666 less the umask.
        if (p.keep_mode && ::fchmod(fd_, p.mode) != 0) {
            const int err = errno;
            ::close(fd_);
            fd_ = -1;
            drop_temp();
            throw error(path_, std::strerror(err));
        }
        return;
    }
}

OutputFile::~OutputFile() {
    if (done_ || is_stdout_) return;
    if (fd_ >= 0) ::close(fd_);
    drop_temp();
}

void OutputFile::drop_temp() {
    if (temp_.empty()) return;
    ::unlink(temp_.c_str());
    if (slot_ < kTempSlots) temp_slots[slot_].store(nullptr);
    temp_.clear();
}

void OutputFile::fail(const char* what, int err) const {
    throw error(path_, std::string(what) + " failed: " + std::strerror(err));
}

void OutputFile::write(const void* data, std::size_t size) {
    if (done_ || fd_ < 0) throw error(path_, "written after it was closed");
    const auto* p = static_cast<const unsigned char*>(data);
    while (size > 0) {
        std::size_t chunk = size;
        if (!regular_ && on_wait) {
            // Wait for room without blocking, so that on_wait can stop a write
            // to a reader that has stopped reading; then write no more than a
            // pipe is sure to take at once.
            pollfd pfd{fd_, POLLOUT, 0};
            const int r = ::poll(&pfd, 1, 50);
            if (r == 0 || (r < 0 && errno == EINTR)) {
                on_wait();
                continue;
            }
            if (r < 0) fail("write", errno);
            if (chunk > PIPE_BUF) chunk = PIPE_BUF;
        }
        const ssize_t n = ::write(fd_, p, chunk);
        if (n < 0) {
            if (errno == EINTR) {
                if (on_wait) on_wait();
                continue;
            }
            fail("write", errno);
        }
        p += n;
        size -= static_cast<std::size_t>(n);
    }
}

void OutputFile::commit() {
    if (done_) return;
    if (is_stdout_) {
        done_ = true;
        return;
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        const int err = errno;
        fail("close", err);
    }
    if (copy_in_) {
        copy_temp_in();
    } else if (!temp_.empty() && ::rename(temp_.c_str(), target_.c_str()) != 0) {
        fail("rename", errno);
    }
    // Forgotten after the rename: a signal in between unlinks a name that is gone.
    if (!temp_.empty() && slot_ < kTempSlots) temp_slots[slot_].store(nullptr);
    done_ = true;
}

void OutputFile::copy_temp_in() {
    // The finished file, copied over the old contents: only this copy (not
    // the work that made the file) can leave the target short, and the room
    // for it is reserved first, while the old contents are still whole.
    const int in = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
    if (in < 0) fail("reopen", errno);
    struct stat st {};
    if (::fstat(in, &st) != 0) {
        const int err = errno;
        ::close(in);
        fail("reopen", err);
    }
    const int out = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (out < 0) {
        const int err = errno;
        ::close(in);
        // Its name went away meanwhile (and the other links with it, or
        // not): the new file takes the name, as a file of one link would.
        if (err == ENOENT) {
            if (::rename(temp_.c_str(), target_.c_str()) != 0) fail("rename", errno);
            return;
        }
        throw error(path_, std::strerror(err));
    }
    if (const int err = ::posix_fallocate(out, 0, st.st_size);
        err != 0 && err != EOPNOTSUPP && err != EINVAL) {
        ::close(in);
        ::close(out);
        fail("write", err); // the old contents untouched, the temporary removed
    }
    std::vector<char> buf(1 << 16);
    int err = 0;
    off_t at = 0;
    for (;;) {
        const ssize_t n = ::read(in, buf.data(), buf.size());
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            err = n < 0 ? errno : 0;
            break;
        }
        for (ssize_t done = 0; done < n && err == 0;) {
            const ssize_t w =
                ::pwrite(out, buf.data() + done, static_cast<std::size_t>(n - done), at);
            if (w < 0 && errno != EINTR) err = errno;
            if (w > 0) done += w, at += w;
        }
        if (err != 0) break;
    }
    if (err == 0 && ::ftruncate(out, st.st_size) != 0) err = errno;
    ::close(in);
    if (::close(out) != 0 && err == 0) err = errno;
    if (err == 0) {
        ::unlink(temp_.c_str());
        return;
    }
    // The file is now part new, part old: the whole new one stays where it
    // is, named, and is no longer a temporary to remove.
    const std::string kept = temp_;
    if (slot_ < kTempSlots) temp_slots[slot_].store(nullptr);
    temp_.clear();
    throw error(path_, std::string("write failed: ") + std::strerror(err) +
                           "; it is left part written, the whole new file is " + shown_path(kept));
}

namespace detail {
void (*temp_window_hook)() = nullptr;
} // namespace detail

void remove_temporaries() noexcept {
    for (std::atomic<const char*>& slot : temp_slots)
        if (const char* name = slot.load()) ::unlink(name);
}

void check_output_path(const std::string& path) {
    const Plan p = plan_for(path);
    if (p.kind == Plan::Kind::to_stdout) return;
    if (p.kind == Plan::Kind::direct) {
        if (::access(p.target.c_str(), F_OK) == 0 && ::access(p.target.c_str(), W_OK) != 0)
            throw error(path, std::strerror(errno));
        return;
    }
    // A temporary made and removed: a folder that refuses new files (/proc/self)
    // is found here, not after a render's last frame.
    std::string name;
    std::size_t slot = kTempSlots;
    const int fd = create_temp(path, p.target, name, slot);
    ::close(fd);
    ::unlink(name.c_str());
    if (slot < kTempSlots) temp_slots[slot].store(nullptr);
}

void write_file_atomic(const std::string& path, const void* data, std::size_t size) {
    OutputFile out(path);
    out.write(data, size);
    out.commit();
}

void write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    write_file_atomic(path, bytes.data(), bytes.size());
}

void write_file_atomic(const std::string& path, std::string_view text) {
    write_file_atomic(path, text.data(), text.size());
}

} // namespace knot
