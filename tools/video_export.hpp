// `knot render --video FILE.mp4`: the y4m frames and the soundtrack of the
// same frames go through ffmpeg (a child process, tools/child_process.hpp)
// into an MP4 that plays in any browser: H.264 in yuv420p, the picture
// upscaled 3x with nearest neighbour (960x600, the pixels stay sharp), AAC,
// 50 fps, the index at the front (faststart).
//
// The file is written by the rules of engine/atomic_file.hpp: ffmpeg writes
// the OutputFile's temporary (or, for a device, FIFO or hard-linked target, a
// temporary file that is copied through at the end), and FILE.mp4 appears
// only once ffmpeg has succeeded. Without finish() ffmpeg is killed and
// nothing is left behind.
#pragma once

#include "engine/atomic_file.hpp"
#include "tools/child_process.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace knot::cli {

// What knot runs, and the one-line error when it is missing.
inline constexpr const char* kFfmpeg = "ffmpeg";
inline constexpr const char* kFfmpegMissing =
    "ffmpeg not found on PATH: install the Debian package ffmpeg";

// How long ffmpeg may go without taking a byte (or, once its input has
// ended, without exiting, whatever it prints) before it is taken for hung and
// killed (an encoder at work takes a frame every few milliseconds; the tail
// after the last frame, encoding the frames in flight and the faststart pass
// moving a file of a few hundred MB, takes seconds).
inline constexpr long long kFfmpegStallMs = 60'000;

// ffmpeg's path on $PATH; throws std::runtime_error(kFfmpegMissing).
std::string find_ffmpeg();

// The container a --video file name asks for, as ffmpeg names it: "mp4" for
// .mp4 and .m4v (and a name without an extension, such as - or a FIFO),
// "mov" for .mov, "matroska" for .mkv, in any case; "" for any other
// extension, which the command refuses (ffmpeg writes a temporary whose name
// says nothing, so the format is always given).
std::string video_container(const std::string& path);

class VideoExport {
  public:
    // Opens the output (its errors: "cannot write PATH: reason"), starts
    // ffmpeg (a path from find_ffmpeg) and queues the y4m header; all before
    // the first frame. Throws std::runtime_error, leaving nothing behind.
    // on_wait runs while a FIFO waits for its reader (OutputFile) and may throw.
    // An ffmpeg hung for stall_ms fails the export ("ffmpeg failed: no
    // progress for 60 s ...").
    VideoExport(const std::string& ffmpeg, const std::string& path, const std::string& y4m_header,
                std::int64_t frames, std::function<void()> on_wait,
                long long stall_ms = kFfmpegStallMs);
    ~VideoExport();
    VideoExport(const VideoExport&) = delete;
    VideoExport& operator=(const VideoExport&) = delete;

    // The soundtrack, as the bytes of a WAV file (fed to ffmpeg as frames go).
    void send_sound(const std::vector<std::uint8_t>& wav);
    // One frame as append_y4m_frame makes it. on_wait runs about every 50 ms
    // while ffmpeg is busy and may throw (a signal) to give up.
    void write_frame(const std::vector<std::uint8_t>& frame, const std::function<void()>& on_wait);
    // Ends the streams, waits for ffmpeg and puts FILE.mp4 in place. Throws
    // "ffmpeg failed: <its last line>" when ffmpeg fails (the temporary it
    // wrote named as FILE.mp4).
    void finish(const std::function<void()>& on_wait);
    // How many frames ffmpeg has encoded, for the progress bar: the last
    // frame counts only once the file is in place.
    std::int64_t frames_done();

  private:
    // Throws "ffmpeg failed: " and its last line; where it printed none, the
    // fallback (when it exited 0) or its exit status.
    [[noreturn]] void fail(const std::function<void()>& on_wait, const std::string& fallback = "");
    std::string path_; // as the user gave it, for messages
    long long stall_ms_;
    OutputFile out_;
    std::string own_temp_; // ffmpeg's file when OutputFile writes straight through
    std::string target_;   // the file ffmpeg writes
    // Declared after the files, so it is killed and waited for before they go.
    std::unique_ptr<ChildProcess> ffmpeg_;
    std::int64_t frames_ = 0;
    std::int64_t encoded_ = 0;
    bool done_ = false;
};

} // namespace knot::cli
