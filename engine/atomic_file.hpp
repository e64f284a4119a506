// The one way knot writes an output file: whole or not at all where the file
// system allows it, straight through where the path is not a plain file.
//
//   nothing there, or a regular file: bytes go to a temporary with a short
//       name in the same folder (".knot-PID-N.tmp", so a 250-character name
//       still works), which is renamed over the path at commit; a file that
//       was there keeps its permission bits.
//   a symlink: followed; its target is written by the rules above (the link
//       itself stays a link), a target that does not exist yet included.
//   a regular file with more than one hard link: written to a temporary as
//       above (or in $TMPDIR, when its folder refuses one), which commit
//       copies into the file (a rename would silently split it from its other
//       names), so every name sees the new contents. The room is reserved
//       first (posix_fallocate); a copy that still fails leaves the file part
//       written and keeps the whole new file, named in the error.
//   a device, a FIFO or a socket (/dev/null, /dev/stdout, a named pipe):
//       written directly, never replaced by a regular file.
//   a folder, or a file the user may not write (read-only): refused; a file
//       no one may write (chmod a-w) is refused for root too.
//   "-": standard output.
// Every write error (a full disk, /dev/full, a closed pipe) throws; nothing
// is silently short. Errors read "cannot write PATH: reason" ("cannot write
// PATH: cannot create a temporary file beside it (reason)" when the folder
// looks writable yet refuses new files, as /proc/self does).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace knot {

class OutputFile {
  public:
    // Opens path by the rules above. Throws std::runtime_error. With on_wait
    // (see below), a FIFO that has no reader yet is waited for, calling it
    // about every 50 ms; without it the open blocks until a reader comes.
    explicit OutputFile(const std::string& path, std::function<void()> on_wait = {});
    // Without commit() a temporary file is removed and the path left as it was.
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void write(const void* data, std::size_t size);
    void write(std::string_view text) { write(text.data(), text.size()); }
    // Closes the file (and renames the temporary into place).
    void commit();

    // The temporary file that commit() renames over the path, or "" when the
    // path is written straight through (for a program that writes the file by
    // its name, such as ffmpeg).
    const std::string& temp_path() const { return temp_; }

    // Called about every 50 ms while a write waits for a slow reader (a full
    // pipe) or is interrupted by a signal; it may throw to abandon the write.
    std::function<void()> on_wait;

  private:
    void fail(const char* what, int err) const;
    void drop_temp();    // removes the temporary and forgets it
    void copy_temp_in(); // commit of a file with other hard links
    std::string path_;   // as given, for messages
    std::string target_; // the file a temporary is renamed over (a symlink's target)
    std::string temp_;   // empty when written directly
    int fd_ = -1;
    std::size_t slot_ = 0; // the temporary's entry for remove_temporaries()
    bool is_stdout_ = false;
    bool regular_ = false; // a regular file: writes never wait for a reader
    bool copy_in_ = false; // committed by copying into target_, not renaming
    bool done_ = false;
};

// An output's name in messages: "-" is stdout, anything else shown_path's.
std::string shown_output(const std::string& path);

// Why dir cannot be made a folder, or "": dir or a folder above it is a file
// ("it is a file, not a folder", "F is a file, not a folder"), a symlink to
// nothing ("F is a symlink to nothing (T)") or in a loop of symlinks. Walks the path as written:
// "link/.." is the link target's parent, which only the file system knows.
std::string folder_blocker(const std::string& dir);

// Makes dir and the folders above it, as std::filesystem::create_directories;
// throws "cannot write DIR: " and folder_blocker's reason, or the system's.
void make_folder(const std::string& dir);

// Throws what OutputFile(path) would throw for a path that cannot be written
// (a folder, a missing or read-only parent folder, a folder that refuses new
// files), leaving nothing behind (a temporary file is made and removed; a
// device or FIFO is not opened): for commands that check every output before
// their first frame.
void check_output_path(const std::string& path);

// The path a chain of symlinks that ends in nothing names (what OutputFile
// creates for it), each link read relative to its own folder; throws
// "cannot write LINK: reason" for a loop or an unreadable link.
std::string dangling_target(const std::string& link);

// Removes the temporary of every OutputFile not yet committed, for a signal
// handler about to end knot (tools/interrupt.hpp): async-signal-safe. It
// must interrupt the thread that writes (or one that does not write): the
// handler then never races a name being freed.
void remove_temporaries() noexcept;

namespace detail {
// A test seam (tests/engine/test_atomic_file.cpp): when set, called between
// a temporary's creation and its listing for remove_temporaries(), where a
// signal must not run its handler.
extern void (*temp_window_hook)();
} // namespace detail

// OutputFile + write + commit.
void write_file_atomic(const std::string& path, const void* data, std::size_t size);
void write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes);
void write_file_atomic(const std::string& path, std::string_view text);

} // namespace knot
