// The MP4 export through ffmpeg (see video_export.hpp).
#include "tools/video_export.hpp"

#include "engine/atomic_file.hpp"
#include "splines/shown_path.hpp"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>
#include <utility>

namespace knot::cli {

namespace {

// What fail() says of an ffmpeg that stopped reading its input and said nothing.
const std::string kStoppedEarly = "it exited before it took every frame (exit status 0)";

// A queue of about two frames: enough to keep ffmpeg busy, and memory stays flat.
constexpr std::size_t kMaxQueued = 256 * 1024;

// A temporary file of our own (for targets written straight through), in the
// system's temporary folder: the target's folder may be /dev. Its errors name
// the output (path), which is what the user asked for.
std::string make_own_temp(const std::string& path) {
    std::error_code ec; // $TMPDIR naming no folder: /tmp, as mkstemp's users do
    std::filesystem::path folder = std::filesystem::temp_directory_path(ec);
    if (ec) folder = "/tmp";
    std::string name = (folder / "knot-video-XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
        throw std::runtime_error("cannot write " + shown_output(path) +
                                 ": cannot create a temporary file in " +
                                 shown_path(folder.string()) + " (" + std::strerror(errno) + ")");
    ::close(fd);
    return name;
}

// The last line ffmpeg printed (its error), or "": at most kMaxLine bytes
// of it, so a program printing garbage (no line breaks) gives one short line.
// ffmpeg ends some errors with lines that only say that it failed
// ("Error initializing output stream 0:1 --", "Conversion failed!"): the
// line with the cause comes before them.
constexpr std::size_t kMaxLine = 200;
bool says_only_failed(const std::string& line) {
    return line == "Conversion failed!" ||
           (line.size() >= 3 && line.compare(line.size() - 3, 3, " --") == 0);
}

std::string last_line(const std::string& text) {
    std::string line;
    for (std::size_t end = text.find_last_not_of(" \t\r\n"); end != std::string::npos;) {
        const std::size_t nl = text.find_last_of("\r\n", end);
        const std::size_t start = nl == std::string::npos ? 0 : nl + 1;
        const std::string here = text.substr(start, end + 1 - start);
        if (line.empty()) line = here;
        if (!says_only_failed(here)) {
            line = here;
            break;
        }
        end = nl == std::string::npos ? nl : text.find_last_not_of(" \t\r\n", nl);
    }
    return line.size() > kMaxLine ? line.substr(0, kMaxLine) + "..." : line;
}

// ffmpeg's arguments (after the program name): y4m on stdin, a WAV on
// descriptor 3, the video to `target` in `container` (from video_container).
std::vector<std::string> ffmpeg_video_args(const std::string& target,
                                           const std::string& container) {
    std::vector<std::string> args = {
        // Quiet: only errors on stderr (read by knot), the frame count on stdout.
        "-hide_banner", "-nostdin", "-loglevel", "error", "-nostats", "-progress", "pipe:1",
        "-stats_period", "0.1",
        // The picture: knot's y4m on stdin; the sound: a WAV on descriptor 3.
        "-f", "yuv4mpegpipe", "-i", "pipe:0", "-f", "wav", "-i", "pipe:3", "-map", "0:v:0", "-map",
        "1:a:0",
        // 3x with nearest neighbour: each demo pixel is a sharp 3x3 block.
        "-vf", "scale=iw*3:ih*3:flags=neighbor",
        // ultrafast has no deblocking filter (which would blur the blocks) and
        // keeps a whole-demo export well inside its time goal (docs/performance.md).
        "-c:v", "libx264", "-preset", "ultrafast", "-crf", "18", "-pix_fmt", "yuv420p",
        // knot's y4m is studio-swing BT.601 (tools/y4m.hpp): say so, or players guess BT.709.
        "-colorspace", "smpte170m", "-color_primaries", "smpte170m", "-color_trc", "smpte170m",
        "-color_range", "tv", "-c:a", "aac", "-b:a", "192k"};
    // MP4 and QuickTime put their index at the front, so a browser plays while loading.
    if (container != "matroska") args.insert(args.end(), {"-movflags", "+faststart"});
    // The temporary's name ends in .tmp: the format cannot be guessed from it.
    args.insert(args.end(), {"-f", container, "-y", target});
    return args;
}

} // namespace

std::string find_ffmpeg() {
    std::string path = find_on_path(kFfmpeg);
    if (path.empty()) throw std::runtime_error(kFfmpegMissing);
    return path;
}

std::string video_container(const std::string& path) {
    const std::filesystem::path name = std::filesystem::path(path).filename();
    if (!name.has_extension()) return "mp4";
    std::string ext = name.extension().string();
    for (char& ch : ext)
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext == ".mp4" || ext == ".m4v") return "mp4";
    if (ext == ".mov") return "mov";
    if (ext == ".mkv") return "matroska";
    return "";
}

VideoExport::VideoExport(const std::string& ffmpeg, const std::string& path,
                         const std::string& y4m_header, std::int64_t frames,
                         std::function<void()> on_wait, long long stall_ms)
    : path_(path), stall_ms_(stall_ms), out_(path, std::move(on_wait)), frames_(frames) {
    target_ = out_.temp_path();
    if (target_.empty()) target_ = own_temp_ = make_own_temp(path);
    try {
        std::vector<std::string> args = ffmpeg_video_args(target_, video_container(path));
        args.insert(args.begin(), kFfmpeg);
        ffmpeg_ = std::make_unique<ChildProcess>(ffmpeg, args, 2);
        ffmpeg_->set_stall_limit(stall_ms);
    } catch (...) {
        if (!own_temp_.empty()) ::unlink(own_temp_.c_str());
        throw;
    }
    ffmpeg_->send(0, std::vector<std::uint8_t>(y4m_header.begin(), y4m_header.end()));
}

VideoExport::~VideoExport() {
    ffmpeg_.reset(); // killed and waited for, before its file goes
    if (!own_temp_.empty()) ::unlink(own_temp_.c_str());
}

void VideoExport::send_sound(const std::vector<std::uint8_t>& wav) {
    ffmpeg_->send(1, wav);
    ffmpeg_->close_input(1);
}

void VideoExport::fail(const std::function<void()>& on_wait, const std::string& fallback) {
    const int status = ffmpeg_->wait(on_wait); // it has stopped reading: let it finish its error
    if (ffmpeg_->stalled())
        throw std::runtime_error(
            "ffmpeg failed: no progress for " +
            (stall_ms_ % 1000 == 0 ? std::to_string(stall_ms_ / 1000) + " s"
                                   : std::to_string(stall_ms_) + " ms") +
            " (it took no input, or did not exit once its input had ended); it was killed");
    std::string why = last_line(ffmpeg_->err());
    // ffmpeg names the file it writes, our temporary; the user knows it by its own name.
    for (std::size_t at = why.find(target_); !target_.empty() && at != std::string::npos;
         at = why.find(target_, at + path_.size()))
        why.replace(at, target_.size(), path_);
    if (why.empty())
        why = fallback.empty() || status != 0 ? "exit status " + std::to_string(status) : fallback;
    throw std::runtime_error("ffmpeg failed: " + why);
}

void VideoExport::write_frame(const std::vector<std::uint8_t>& frame,
                              const std::function<void()>& on_wait) {
    ffmpeg_->send(0, frame);
    if (!ffmpeg_->pump([this] { return ffmpeg_->queued(0) < kMaxQueued; }, on_wait))
        fail(on_wait, kStoppedEarly);
}

void VideoExport::finish(const std::function<void()>& on_wait) {
    if (ffmpeg_->wait(on_wait) != 0) fail(on_wait);
    // An ffmpeg that says it succeeded yet took not every frame, or wrote
    // nothing (a wrong program of that name), has not made the video.
    if (ffmpeg_->input_broken()) fail(on_wait, kStoppedEarly);
    std::error_code ec;
    if (std::filesystem::file_size(target_, ec) == 0 || ec)
        throw std::runtime_error("ffmpeg failed: it wrote no video (exit status 0)");
    if (!own_temp_.empty()) {
        // A device or FIFO: the finished file goes through as bytes
        // (on_wait: a reader that stopped reading must not keep a signal out).
        out_.on_wait = on_wait;
        std::FILE* in = std::fopen(own_temp_.c_str(), "rb");
        if (in == nullptr)
            throw std::runtime_error("cannot read " + shown_path(own_temp_) + ": " +
                                     std::strerror(errno));
        std::vector<char> buf(1 << 16);
        std::size_t n;
        while ((n = std::fread(buf.data(), 1, buf.size(), in)) > 0)
            out_.write(buf.data(), n);
        std::fclose(in);
    }
    out_.commit();
    done_ = true;
}

std::int64_t VideoExport::frames_done() {
    if (done_) return frames_;
    // ffmpeg's -progress lines: "frame=123", "fps=...", ..., "progress=continue".
    std::string& text = ffmpeg_->out();
    const std::size_t end = text.rfind('\n');
    if (end == std::string::npos) return encoded_;
    std::size_t at = text.rfind("frame=", end);
    while (at != std::string::npos && at > 0 && text[at - 1] != '\n')
        at = text.rfind("frame=", at - 1);
    if (at != std::string::npos) encoded_ = std::strtoll(text.c_str() + at + 6, nullptr, 10);
    text.erase(0, end + 1);
    return encoded_ < frames_ ? encoded_ : frames_ - 1;
}

} // namespace knot::cli
