// The one output writer: replace a regular file by rename (keeping its mode),
// write through symlinks, hard links, devices and FIFOs, fail on every write
// error, and never leave a temporary behind.
#include "engine/atomic_file.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace knot;
namespace fs = std::filesystem;

namespace {

fs::path empty_dir(const std::string& name) {
    return knot::test::fresh_dir("engine_atomic/" + name);
}

std::string read_all(const fs::path& p) {
    return knot::test::read_file(p.string());
}

void put(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

long entries(const fs::path& d) {
    return std::distance(fs::directory_iterator(d), fs::directory_iterator());
}

std::string error_of(const std::string& path, const std::string& text) {
    try {
        write_file_atomic(path, text);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

mode_t mode_of(const fs::path& p) {
    struct stat st {};
    REQUIRE(::lstat(p.c_str(), &st) == 0);
    return st.st_mode;
}

} // namespace

TEST_CASE("a regular file is replaced whole and keeps its permission bits") {
    const fs::path d = empty_dir("mode");
    const fs::path p = d / "secret.txt";
    put(p, "old");
    REQUIRE(::chmod(p.c_str(), 0600) == 0);
    write_file_atomic(p.string(), "new text");
    CHECK(read_all(p) == "new text");
    CHECK((mode_of(p) & 07777) == 0600);
    CHECK(entries(d) == 1);

    // A new file gets 0666 less the umask, as any program's would.
    const mode_t mask = ::umask(022);
    ::umask(mask);
    write_file_atomic((d / "fresh.txt").string(), "x");
    CHECK((mode_of(d / "fresh.txt") & 07777) == (0666 & ~mask));
}

TEST_CASE("a symlink is written through: the link stays a link, its target changes") {
    const fs::path d = empty_dir("symlink");
    fs::create_directories(d / "real");
    put(d / "real/target.txt", "old");
    fs::create_symlink("real/target.txt", d / "link.txt");
    write_file_atomic((d / "link.txt").string(), "through the link");
    CHECK(fs::is_symlink(d / "link.txt"));
    CHECK(read_all(d / "real/target.txt") == "through the link");
    CHECK(entries(d) == 2);
    CHECK(entries(d / "real") == 1); // the temporary went beside the target, and is gone

    // A link to a file that does not exist yet creates the file.
    fs::create_symlink("real/later.txt", d / "dangling");
    write_file_atomic((d / "dangling").string(), "made");
    CHECK(fs::is_symlink(d / "dangling"));
    CHECK(read_all(d / "real/later.txt") == "made");
}

TEST_CASE("a symlink to nothing yet: the file it names appears whole, or not at all") {
    const fs::path d = empty_dir("dangling");
    fs::create_directories(d / "real");
    // Through two links, the second relative to its own folder.
    fs::create_symlink("real/hop", d / "link");
    fs::create_symlink("file.txt", d / "real/hop");
    {
        OutputFile out((d / "link").string());
        out.write("half of it");
        CHECK(entries(d / "real") == 2); // the link and a temporary beside the file-to-be
    }
    CHECK(entries(d / "real") == 1); // given up: no file.txt, no temporary
    CHECK_FALSE(fs::exists(d / "real/file.txt"));
    write_file_atomic((d / "link").string(), "whole");
    CHECK(fs::is_symlink(d / "link"));
    CHECK(fs::is_symlink(d / "real/hop"));
    CHECK(read_all(d / "real/file.txt") == "whole");
    CHECK(entries(d / "real") == 2);
    // A loop of links is an error naming the path.
    fs::create_symlink("loop2", d / "loop1");
    fs::create_symlink("loop1", d / "loop2");
    CHECK(error_of((d / "loop1").string(), "x") ==
          "cannot write " + (d / "loop1").string() + ": Too many levels of symbolic links");
}

TEST_CASE("a file with two hard links: both names see the new contents, and only once it is "
          "whole") {
    const fs::path d = empty_dir("hardlink");
    put(d / "a", "old");
    ::chmod((d / "a").c_str(), 0640);
    fs::create_hard_link(d / "a", d / "b");
    {
        OutputFile out((d / "a").string());
        out.write("sha");
        // Until commit the file is as it was, beside the temporary.
        CHECK(read_all(d / "b") == "old");
        CHECK(entries(d) == 3);
        out.write("red");
        out.commit();
    }
    CHECK(read_all(d / "b") == "shared");
    CHECK(fs::hard_link_count(d / "a") == 2);
    CHECK((mode_of(d / "a") & 07777) == 0640);
    CHECK(entries(d) == 2);
    // Never committed (an interrupted or failed write): untouched, no temporary.
    {
        OutputFile out((d / "b").string());
        out.write("half");
    }
    CHECK(read_all(d / "a") == "shared");
    CHECK(entries(d) == 2);
    // Through a symlink to one of the names.
    fs::create_symlink("a", d / "link");
    write_file_atomic((d / "link").string(), "linked");
    CHECK(read_all(d / "b") == "linked");
    CHECK(fs::is_symlink(d / "link"));
    CHECK(entries(d) == 3);
    // The name removed while the file was written: the new file takes it,
    // the other name keeps what it had.
    {
        OutputFile out((d / "a").string());
        out.write("renamed");
        fs::remove(d / "a");
        out.commit();
    }
    CHECK(read_all(d / "a") == "renamed");
    CHECK(read_all(d / "b") == "linked");
    CHECK(fs::hard_link_count(d / "a") == 1);
    CHECK(entries(d) == 3);
}

TEST_CASE("devices are written, never replaced, and every write error fails") {
    write_file_atomic("/dev/null", "gone");
    CHECK(S_ISCHR(mode_of("/dev/null")));
    CHECK(error_of("/dev/full", "x") ==
          "cannot write /dev/full: write failed: No space left on device");
    CHECK(S_ISCHR(mode_of("/dev/full")));
}

TEST_CASE("a FIFO is written directly for its reader") {
    const fs::path d = empty_dir("fifo");
    const fs::path f = d / "pipe";
    REQUIRE(::mkfifo(f.c_str(), 0600) == 0);
    std::string got;
    std::thread reader([&] { got = read_all(f); });
    write_file_atomic(f.string(), "through the fifo");
    reader.join();
    CHECK(got == "through the fifo");
    CHECK(S_ISFIFO(mode_of(f)));
    CHECK(entries(d) == 1);
}

TEST_CASE("folders, missing folders and empty names are refused before anything is created") {
    const fs::path d = empty_dir("refused");
    CHECK(error_of(d.string(), "x") == "cannot write " + d.string() + ": Is a directory");
    CHECK_THROWS_WITH_AS(check_output_path(d.string()),
                         ("cannot write " + d.string() + ": Is a directory").c_str(),
                         std::runtime_error);
    const std::string missing = (d / "no/such/x.png").string();
    CHECK_THROWS_WITH_AS(check_output_path(missing),
                         ("cannot write " + missing + ": No such file or directory").c_str(),
                         std::runtime_error);
    CHECK(error_of("", "x") == "cannot write '': an empty file name");
    check_output_path((d / "fine.png").string());
    check_output_path("-");
    CHECK(entries(d) == 0);
}

TEST_CASE("a name with a newline or an escape byte is shown quoted and escaped, on one line") {
    const fs::path d = empty_dir("control_names");
    CHECK(error_of((d / "no\ndir/x.png").string(), "x") ==
          "cannot write \"" + d.string() + "/no\\ndir/x.png\": No such file or directory");
    CHECK_THROWS_WITH_AS(
        check_output_path((d / "a\x1b[2J/x").string()),
        ("cannot write \"" + d.string() + "/a\\x1b[2J/x\": No such file or directory").c_str(),
        std::runtime_error);
    fs::create_directory(d / "tab\tdir");
    CHECK(error_of((d / "tab\tdir").string(), "x") ==
          "cannot write \"" + d.string() + "/tab\\tdir\": Is a directory");
    // The file itself is written under its real name.
    write_file_atomic((d / "new\nline").string(), std::string_view("ok"));
    CHECK(read_all(d / "new\nline") == "ok");
}

TEST_CASE("a 250-character name works: the temporary's name is short") {
    const fs::path d = empty_dir("long");
    const std::string name(250, 'n');
    write_file_atomic((d / name).string(), "long");
    CHECK(read_all(d / name) == "long");
    CHECK(entries(d) == 1);
}

TEST_CASE("an output never committed leaves the old file as it was and no temporary") {
    const fs::path d = empty_dir("abandon");
    put(d / "keep", "old");
    {
        OutputFile out((d / "keep").string());
        out.write("half of it");
        CHECK(entries(d) == 2); // the temporary is there while writing
    }
    CHECK(read_all(d / "keep") == "old");
    CHECK(entries(d) == 1);
}

TEST_CASE("a write to a full pipe calls on_wait, which can abandon it") {
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    struct Stop {};
    int waits = 0;
    {
        OutputFile out("/dev/fd/" + std::to_string(fds[1]));
        out.on_wait = [&] {
            if (++waits == 3) throw Stop{};
        };
        const std::string big(1 << 20, 'x'); // far more than a pipe holds
        CHECK_THROWS_AS(out.write(big), Stop);
    }
    CHECK(waits == 3);
    ::close(fds[0]);
    ::close(fds[1]);
}

TEST_CASE("a FIFO with no reader: on_wait is called while the open waits, and can abandon it; "
          "a reader that comes gets the bytes") {
    const fs::path d = empty_dir("fifo");
    const std::string fifo = (d / "f").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    struct Stop {};
    int waits = 0;
    CHECK_THROWS_AS(OutputFile(fifo,
                               [&] {
                                   if (++waits == 3) throw Stop{};
                               }),
                    Stop);
    CHECK(waits == 3);
    // A reader opens the FIFO while the open waits for one.
    int reader = -1;
    {
        OutputFile out(fifo, [&] {
            if (reader < 0) reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
        });
        out.write("abc");
        out.commit();
    }
    REQUIRE(reader >= 0);
    char got[8] = {};
    CHECK(::read(reader, got, sizeof got) == 3);
    CHECK(std::string(got) == "abc");
    ::close(reader);
}

TEST_CASE("a pipe without a reader is a write error naming the broken pipe") {
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    ::close(fds[0]);
    // SIGPIPE ignored, as knot's main does.
    struct sigaction ign {
    }, old{};
    ign.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ign, &old);
    const std::string path = "/dev/fd/" + std::to_string(fds[1]);
    CHECK(error_of(path, "x") == "cannot write " + path + ": write failed: Broken pipe");
    ::sigaction(SIGPIPE, &old, nullptr);
    ::close(fds[1]);
}

TEST_CASE("a folder in the way is refused, untouched, with no temporary left") {
    const fs::path d = empty_dir("busy");
    const fs::path target = d / "busy";
    fs::create_directory(target);
    put(target / "keep.txt", "keep");
    CHECK(error_of(target.string(), "abc") ==
          "cannot write " + target.string() + ": Is a directory");
    CHECK(entries(d) == 1);
    CHECK(read_all(target / "keep.txt") == "keep");
}

TEST_CASE("an unwritable folder is a clear error") {
    CHECK(error_of("/nonexistent-knot-folder/frame.png", "x") ==
          "cannot write /nonexistent-knot-folder/frame.png: No such file or directory");
    CHECK_FALSE(fs::exists("/nonexistent-knot-folder"));
}

TEST_CASE("a folder that refuses new files: the error names the output and says why") {
    // /proc/self/mem exists and root may write it, but /proc/self takes no
    // new file; "No such file or directory" alone was untrue of the output.
    const std::string want = "cannot write /proc/self/mem: cannot create a temporary file beside "
                             "it (No such file or directory)";
    CHECK(error_of("/proc/self/mem", "x") == want);
    CHECK_THROWS_WITH_AS(check_output_path("/proc/self/mem"), want.c_str(), std::runtime_error);
    // A missing folder is still said plainly.
    CHECK(error_of("/proc/self/no/x", "x") == "cannot write /proc/self/no/x: No such file or "
                                              "directory");
}

TEST_CASE("check_output_path finds what the write would, and leaves no temporary") {
    const fs::path d = empty_dir("check_leaves_nothing");
    check_output_path((d / "new.png").string());
    CHECK(entries(d) == 0);
}

TEST_CASE("a file no one may write is refused, for root too (access() lets root write it)") {
    const fs::path d = empty_dir("no_write_bits");
    for (const mode_t mode : {0444, 0400, 0}) {
        CAPTURE(mode);
        const fs::path f = d / "ro";
        put(f, "protected");
        ::chmod(f.c_str(), mode);
        const std::string want = "cannot write " + f.string() +
                                 ": the file is read-only (no write permission for anyone)";
        CHECK(error_of(f.string(), "new") == want);
        CHECK_THROWS_WITH_AS(check_output_path(f.string()), want.c_str(), std::runtime_error);
        CHECK(read_all(f) == "protected");
        CHECK(entries(d) == 1); // no temporary
        fs::remove(f);
    }
    // Through a symlink, and with a second hard link (written in place otherwise).
    put(d / "target", "protected");
    ::chmod((d / "target").c_str(), 0444);
    fs::create_symlink("target", d / "link");
    fs::create_hard_link(d / "target", d / "hard");
    CHECK(error_of((d / "link").string(), "new")
              .ends_with(": the file is read-only (no write "
                         "permission for anyone)"));
    CHECK(error_of((d / "hard").string(), "new")
              .ends_with(": the file is read-only (no write "
                         "permission for anyone)"));
    CHECK(read_all(d / "target") == "protected");
    // One write bit (here the owner's, who writes it) is enough.
    ::chmod((d / "target").c_str(), 0200);
    CHECK(error_of((d / "target").string(), "new") == "no error");
}

namespace {

std::string g_window_folder;    // where the temporary is being made
bool g_window_had_temp = false; // the temporary was there when the seam ran
extern "C" void remove_on_signal(int) {
    remove_temporaries(); // as knot's own handler does (tools/interrupt.cpp)
}

} // namespace

TEST_CASE("a signal between a temporary's creation and its listing still removes it") {
    // The seam raises the signal inside the window. Before, its handler ran
    // there, found the temporary unlisted and left it behind; now the signal
    // waits until the temporary is listed, and its handler removes it.
    const fs::path d = empty_dir("signal_window");
    struct sigaction act {
    }, old{};
    act.sa_handler = remove_on_signal;
    sigemptyset(&act.sa_mask);
    REQUIRE(sigaction(SIGUSR1, &act, &old) == 0);
    detail::temp_window_hook = [] {
        g_window_had_temp = entries(fs::path(g_window_folder)) == 1;
        ::raise(SIGUSR1);
    };
    g_window_folder = d.string();
    {
        OutputFile out((d / "x.png").string());
        detail::temp_window_hook = nullptr;
        CHECK(g_window_had_temp); // the seam ran with the temporary there
        CHECK_FALSE(out.temp_path().empty());
        CHECK_FALSE(fs::exists(out.temp_path())); // the handler removed it
        CHECK(entries(d) == 0);
    }
    detail::temp_window_hook = nullptr;
    sigaction(SIGUSR1, &old, nullptr);
    CHECK(entries(d) == 0);
}
