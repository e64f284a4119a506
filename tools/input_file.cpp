// Reading a file the user names (a track file, a music file): a regular file
// only, bounded in size, refused before it is read when it cannot be one.
#include "tools/input_file.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

namespace knot::cli {

namespace {

// procfs, sysfs and their kin: files that say they are regular but are made
// up as they are read (/proc/kmsg blocks forever; /proc/self/... changes).
bool kernel_file_system(const std::string& path) {
    struct statfs fs {};
    if (::statfs(path.c_str(), &fs) != 0) return false;
    constexpr long kProc = 0x9fa0, kSys = 0x62656572, kDebug = 0x64626720, kTrace = 0x74726163,
                   kSecurity = 0x73636673, kCgroup = 0x27e0eb, kCgroup2 = 0x63677270,
                   kBpf = static_cast<long>(0xcafe4a11);
    const long t = static_cast<long>(fs.f_type);
    return t == kProc || t == kSys || t == kDebug || t == kTrace || t == kSecurity ||
           t == kCgroup || t == kCgroup2 || t == kBpf;
}

} // namespace

bool read_input_file(const std::string& path, long long max_bytes, const std::string& kind,
                     std::string& bytes, std::string& why) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        why = std::strerror(errno);
        return false;
    }
    if (S_ISDIR(st.st_mode)) {
        why = "it is a folder";
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        why = "it is not a regular file";
        return false;
    }
    if (kernel_file_system(path)) {
        why = "it is a kernel file (/proc, /sys), not a " + kind;
        return false;
    }
    if (st.st_size > max_bytes) {
        why = "it is larger than " + std::to_string(max_bytes >> 20) + " MiB";
        return false;
    }
    // Read at most one byte past the limit: a file that grows while it is read stays bounded.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        why = std::strerror(errno);
        return false;
    }
    bytes.clear();
    bytes.reserve(static_cast<std::size_t>(st.st_size)); // not twice the file while it grows
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            why = std::string("read error: ") + std::strerror(errno);
            ::close(fd);
            return false;
        }
        if (n == 0) break;
        bytes.append(buf, static_cast<std::size_t>(n));
        if (static_cast<long long>(bytes.size()) > max_bytes) {
            why = "it is larger than " + std::to_string(max_bytes >> 20) + " MiB";
            ::close(fd);
            return false;
        }
    }
    ::close(fd);
    return true;
}

} // namespace knot::cli
