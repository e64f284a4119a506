// `knot render`: the demo to PNG frames (and/or a YUV4MPEG2 stream, a WAV,
// an MP4 through ffmpeg: tools/video_export.hpp), headless.
// Worker threads render and encode frames; the main thread writes the video
// stream in frame order. At most a few frames are in flight at any time, so
// memory does not grow with the length of the demo.
#include "effects/demo.hpp"
#include "effects/stills.hpp"
#include "engine/atomic_file.hpp"
#include "engine/png.hpp"
#include "engine/wav.hpp"
#include "splines/shown_path.hpp"
#include "tools/commands.hpp"
#include "tools/frame_pipeline.hpp"
#include "tools/interrupt.hpp"
#include "tools/music_file.hpp"
#include "tools/output_clash.hpp"
#include "tools/parse_args.hpp"
#include "tools/progress.hpp"
#include "tools/soundtrack.hpp"
#include "tools/track_source.hpp"
#include "tools/user_textures.hpp"
#include "tools/video_export.hpp"
#include "tools/y4m.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <system_error>
#include <thread>
#include <unistd.h>
#include <vector>

namespace knot::cli {

namespace {

struct RenderArgs {
    std::string out = "out/frames";
    std::string from, to, step = "1", jobs;
    std::string interp = "spline";
    std::string tracks;
    std::string y4m;
    std::string wav;
    std::string video; // --video FILE.mp4 (tools/video_export.hpp)
    std::string music; // --music FILE; empty: the demo's own synth (tools/soundtrack.hpp)
    std::string chroma = "420jpeg";    // what H.264 players expect
    std::vector<std::string> textures; // --texture NAME=FILE.png
    std::string every = "10";          // --trail: every N-th frame
    bool compare = false;
    bool trail = false;
    bool falcon = false;
    CLI::Option* out_option = nullptr;
};

int default_jobs() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : n > 256 ? 256 : static_cast<int>(n);
}

std::string frame_name(Frame f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%05d.png", static_cast<int>(f));
    return buf;
}

// DIR/NAME, with no doubled slash when DIR ends in one ("out/").
std::string in_folder(const std::string& dir, const std::string& name) {
    return (std::filesystem::path(dir) / name).string();
}

// Makes the folder, then checks that `first`, the first file to go in it, can
// be written (a folder that refuses new files is found before any frame).
void make_output_dir(const std::string& dir, const std::string& first) {
    make_folder(dir);
    check_output_path(first);
}

// Whether file is named as a file directly in folder dir, by the names alone
// ("shots/a.wav" and "./shots/../shots/a.wav" are in "shots/").
bool directly_in(const std::string& file, const std::string& dir) {
    if (file.empty() || file == "-") return false;
    std::error_code ef, ed;
    const std::filesystem::path f = std::filesystem::absolute(file, ef).lexically_normal();
    std::filesystem::path d = std::filesystem::absolute(dir, ed).lexically_normal();
    if (ef || ed || !f.has_filename()) return false;
    if (!d.has_filename()) d = d.parent_path(); // "shots/" is "shots"
    return f.parent_path() == d;
}

// The soundtrack of frames from..to (every frame, whatever --step is), 960
// stereo samples each, as the bytes of a WAV file; check may throw (a signal).
std::vector<std::uint8_t> soundtrack_wav(Soundtrack& sound, Frame from, Frame to,
                                         const std::function<void()>& check) {
    return encode_wav(render_soundtrack(sound, from, to, check), synth::kSampleRate);
}

// What a run writes, decided from the flags alone (nothing read or written yet).
struct RenderPlan {
    Frame from = 0, to = 0, step = 1;
    std::int64_t frames = 0; // from, from + step, ... up to to
    int jobs = 1;
    bool to_stdout = false;  // --y4m -
    bool write_pngs = false; // PNG frames into --out
    bool pictures = false;   // frames rendered at all (PNG or video)
    Chroma chroma = Chroma::c420jpeg;
    RenderOptions options;
    int width = kScreenW, height = kScreenH; // of each picture (--compare: both side by side)

    Frame frame(std::int64_t index) const { return static_cast<Frame>(from + index * step); }
};

std::vector<NamedPath> render_inputs(const RenderArgs& a) {
    std::vector<NamedPath> inputs = {{"--tracks", a.tracks}, {"--music", a.music}};
    for (const std::string& file : user_texture_files(a.textures))
        inputs.push_back({"--texture", file});
    return inputs;
}

// Whether name is frame_NNNNN.png of a frame the plan renders.
bool planned_frame_name(const RenderPlan& p, const std::string& name) {
    if (name.size() != 15 || name.find_first_not_of("0123456789", 6) != 11) return false;
    const Frame f = static_cast<Frame>(std::stoi(name.substr(6, 5)));
    return f >= p.from && f <= p.to && (f - p.from) % p.step == 0 && frame_name(f) == name;
}

// The frames --out DIR will write that are another path of the command line:
// one named like it (--tracks DIR/frame_00001.png, --y4m DIR/frame_00000.png)
// or an existing frame that is the same file (a symlink or hard link to it).
// They go first among the outputs, so a clash is refused like any other.
void add_frames_named(const RenderPlan& p, const std::string& dir,
                      const std::vector<NamedPath>& inputs, std::vector<NamedPath>& outputs) {
    std::vector<NamedPath> frames;
    const auto add = [&](const std::string& name) {
        const NamedPath frame{"--out", in_folder(dir, name)};
        if (std::none_of(frames.begin(), frames.end(),
                         [&](const NamedPath& f) { return f.path == frame.path; }))
            frames.push_back(frame);
    };
    std::vector<std::pair<dev_t, ino_t>> files; // the named paths that are regular files
    const std::vector<NamedPath>* lists[] = {&inputs, &outputs};
    for (const std::vector<NamedPath>* list : lists)
        for (const NamedPath& named : *list) {
            if (named.path.empty() || named.path == "-") continue;
            const std::string name = std::filesystem::path(named.path).filename().string();
            if (planned_frame_name(p, name)) add(name);
            struct stat st {};
            if (::stat(named.path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
                files.emplace_back(st.st_dev, st.st_ino);
        }
    std::error_code ec;
    if (!files.empty())
        for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
            const std::string name = entry.path().filename().string();
            struct stat st {};
            if (!planned_frame_name(p, name) || ::stat(entry.path().c_str(), &st) != 0) continue;
            for (const auto& [dev, ino] : files)
                if (st.st_dev == dev && st.st_ino == ino) add(name);
        }
    outputs.insert(outputs.begin(), frames.begin(), frames.end());
}

RenderPlan plan_render(const RenderArgs& a) {
    const Frame count = demo_frame_count();
    const FrameRange range = parse_frame_range(a.from, a.to, count - 1);
    RenderPlan p;
    p.from = range.from;
    p.to = range.to;
    p.step = static_cast<Frame>(parse_int(a.step, 1, count, "--step"));
    p.frames = (p.to - p.from) / p.step + 1;
    p.jobs =
        a.jobs.empty() ? default_jobs() : static_cast<int>(parse_int(a.jobs, 1, 256, "--jobs"));
    p.to_stdout = a.y4m == "-";
    refuse_terminal_stdout("--y4m", a.y4m);
    refuse_terminal_stdout("--wav", a.wav);
    refuse_terminal_stdout("--video", a.video);
    if (!a.video.empty() && p.step != 1)
        throw UsageError("--video takes every frame: it cannot be used with --step");
    if (!a.video.empty() && video_container(a.video).empty())
        throw UsageError("--video '" + shown_path(a.video) +
                         "': name the file .mp4, .m4v, .mov or .mkv (the name chooses the "
                         "container)");
    // With only --y4m, --wav or --video the PNG frames are not written unless --out asks for them.
    p.write_pngs = (a.y4m.empty() && a.wav.empty() && a.video.empty()) || a.out_option->count() > 0;
    p.pictures = p.write_pngs || !a.y4m.empty() || !a.video.empty();
    const std::vector<NamedPath> inputs = render_inputs(a);
    std::vector<NamedPath> outputs = {{"--video", a.video}, {"--y4m", a.y4m}, {"--wav", a.wav}};
    if (p.write_pngs) add_frames_named(p, a.out, inputs, outputs);
    refuse_output_clashes(inputs, outputs);
    refuse_other_extension("--wav", a.wav, ".wav", "--wav writes WAV");
    refuse_other_extension("--y4m", a.y4m, ".y4m", "--y4m writes YUV4MPEG2");
    p.chroma = a.chroma == "420jpeg" ? Chroma::c420jpeg : Chroma::c444;
    p.options = RenderOptions{a.interp == "linear" ? EvalMode::linear : EvalMode::spline, a.falcon};
    if (a.compare) {
        p.width = kStillWidth;
        p.height = kStillHeight;
    }
    return p;
}

// A PNG of a guarded render: a frame name that is a FIFO with no reader (or a
// slow one) waits for it, and a signal still stops the render meanwhile.
void write_png_file(const std::string& path, const std::vector<std::uint8_t>& png,
                    const InterruptGuard& interrupt) {
    OutputFile out(path, [&interrupt] { interrupt.check(); });
    out.write(png.data(), png.size());
    out.commit();
}

// While ffmpeg works: Ctrl-C still stops it, and the bar shows the frames it has encoded.
std::function<void()> video_wait(VideoExport& mp4, InterruptGuard& interrupt, Progress& progress) {
    return [m = &mp4, i = &interrupt, bar = &progress] {
        i->check();
        bar->update(m->frames_done());
    };
}

// Renders every planned frame on p.jobs threads; writes the PNGs from the
// workers and the videos (if any) in frame order. Throws Interrupted on a signal.
void render_pictures(const RenderArgs& a, const RenderPlan& p, const Demo& demo, Y4mWriter* video,
                     VideoExport* mp4, InterruptGuard& interrupt, Progress& progress) {
    std::vector<std::unique_ptr<Framebuffer>> buffers;
    for (int i = 0; i < p.jobs; ++i)
        buffers.push_back(std::make_unique<Framebuffer>());
    run_ordered(
        p.jobs, p.frames, 2 * p.jobs + 2,
        [&](int worker, std::int64_t index) {
            interrupt.check(); // a frame already started is finished and written whole
            const Frame f = p.frame(index);
            Framebuffer& fb = *buffers[static_cast<std::size_t>(worker)];
            Still still;
            const Pixel* pixels = fb.color.data();
            if (a.compare) {
                still = compare_still(demo, f, a.falcon);
                pixels = still.pixels.data();
            } else {
                render_frame(demo, f, p.options, fb);
            }
            if (p.write_pngs)
                write_png_file(in_folder(a.out, frame_name(f)),
                               encode_png(pixels, p.width, p.height, p.width), interrupt);
            std::vector<std::uint8_t> yuv;
            if (video || mp4) append_y4m_frame(pixels, p.width, p.height, p.width, p.chroma, yuv);
            return yuv;
        },
        [&](std::int64_t index, std::vector<std::uint8_t>& yuv) {
            if (video) video->write(yuv);
            if (mp4) mp4->write_frame(yuv, video_wait(*mp4, interrupt, progress));
            progress.update(mp4 ? mp4->frames_done() : index + 1);
        });
}

// The summary lines on stdout (none when stdout is the video or sound stream).
void print_summary(const RenderArgs& a, const RenderPlan& p, bool video) {
    if (p.to_stdout || a.video == "-" || a.wav == "-") return;
    const long long frames = static_cast<long long>(p.frames);
    const Frame end = p.frame(p.frames - 1);
    if (p.write_pngs && frames == 1)
        std::printf("knot render: 1 frame, %s\n",
                    shown_path(in_folder(a.out, frame_name(p.from))).c_str());
    else if (p.write_pngs)
        std::printf("knot render: %lld frames in %s (%s .. %s)\n", frames,
                    shown_path(a.out).c_str(), frame_name(p.from).c_str(), frame_name(end).c_str());
    if (video)
        std::printf("knot render: %lld frame%s of video in %s\n", frames, frames == 1 ? "" : "s",
                    shown_path(a.y4m).c_str());
    if (!a.video.empty())
        std::printf("knot render: %lld frame%s of video with sound (%dx%d H.264, AAC) in %s\n",
                    frames, frames == 1 ? "" : "s", 3 * p.width, 3 * p.height,
                    shown_path(a.video).c_str());
    if (!a.wav.empty()) {
        const long long sound = static_cast<long long>(p.to - p.from + 1);
        std::printf("knot render: %lld frame%s of sound (%lld samples at 48000 Hz) in %s\n", sound,
                    sound == 1 ? "" : "s", sound * synth::kSamplesPerFrame,
                    shown_path(a.wav).c_str());
    }
}

// --trail: one PNG, DIR/trail_FROM_TO.png, linear and spline side by side.
int run_trail(const RenderArgs& a) {
    const FrameRange range = parse_frame_range(a.from, a.to, demo_frame_count() - 1);
    const Frame every = static_cast<Frame>(parse_int(a.every, 1, demo_frame_count(), "--every"));
    const std::size_t n = trail_frames(range.from, range.to, every).size();
    if (n > static_cast<std::size_t>(kMaxTrailFrames))
        throw UsageError("--trail: " + std::to_string(range.from) + ".." +
                         std::to_string(range.to) + " every " + std::to_string(every) + " is " +
                         std::to_string(n) + " frames; at most " + std::to_string(kMaxTrailFrames) +
                         " overlay well (a shorter range or a larger --every)");
    char name[48];
    std::snprintf(name, sizeof name, "trail_%05d_%05d.png", static_cast<int>(range.from),
                  static_cast<int>(range.to));
    const std::string path = in_folder(a.out, name);
    refuse_output_clashes(render_inputs(a), {{"--out", path}});
    const LoadedDemo loaded = load_demo_or_fail(a.tracks, load_user_textures(a.textures));
    make_output_dir(a.out, path);
    InterruptGuard interrupt;
    try {
        const Still still = trail_still(*loaded.demo, range.from, range.to, every, a.falcon,
                                        [&interrupt] { interrupt.check(); });
        write_png_file(path,
                       encode_png(still.pixels.data(), still.width, still.height, still.width),
                       interrupt);
    } catch (const Interrupted& stop) {
        std::fprintf(stderr, "knot render: interrupted (signal %d); no trail written\n",
                     stop.signal);
        return 128 + stop.signal;
    }
    std::printf("knot render: trail of %zu frame%s (%d..%d every %d), linear | spline, in %s\n", n,
                n == 1 ? "" : "s", static_cast<int>(range.from), static_cast<int>(range.to),
                static_cast<int>(every), shown_path(path).c_str());
    return 0;
}

int run_render(const RenderArgs& a) {
    if (a.out == "-")
        throw UsageError("--out -: --out names the folder for the PNG frames (--y4m -, --wav - "
                         "and --video - write to stdout)");
    if (a.trail) return run_trail(a);
    const RenderPlan p = plan_render(a);
    // Everything that can fail before the first frame fails here, with nothing written.
    const std::string ffmpeg = a.video.empty() ? "" : find_ffmpeg();
    const LoadedDemo loaded = load_demo_or_fail(a.tracks, load_user_textures(a.textures));
    // A --music file is decoded (and so checked) even when no sound is written.
    std::unique_ptr<Soundtrack> sound;
    if (!a.wav.empty() || !a.music.empty() || !a.video.empty())
        sound = make_soundtrack(*loaded.demo, p.options.mode, a.music);
    if (!a.music.empty() && load_music(a.music)->cut)
        std::fprintf(stderr, "knot render: music %s\n", sound->describe().c_str());
    // --out's folder is made first when another output goes straight into it
    // (`--out shots --wav shots/a.wav`), last otherwise, so that a refused
    // --wav or --video elsewhere leaves no new folder behind.
    const bool out_first = directly_in(a.wav, a.out) || directly_in(a.video, a.out);
    const auto make_out = [&] { make_output_dir(a.out, in_folder(a.out, frame_name(p.from))); };
    if (p.write_pngs && out_first) make_out();
    if (!a.video.empty()) check_output_path(a.video);
    if (!a.wav.empty()) check_output_path(a.wav);
    if (p.write_pngs && !out_first) make_out();
    // The signals are watched before the video's temporary file exists, so
    // none can end knot with the temporary left behind.
    InterruptGuard interrupt;
    // A FIFO without a reader or a reader that stopped reading must not keep
    // Ctrl-C from working: every output's waits check for a signal.
    const std::function<void()> check = [&interrupt] { interrupt.check(); };
    const Demo& demo = *loaded.demo;
    std::unique_ptr<Y4mWriter> video;
    std::unique_ptr<VideoExport> mp4; // --video: ffmpeg starts here, before the first frame
    // The sound is made whole (about 0.5 s for the demo) on a bar of its
    // own: before the pictures for --video (ffmpeg takes it first), after
    // them for --wav.
    const bool bars = stderr_is_terminal();
    Progress sound_progress(p.to - p.from + 1, bars, stderr, "frames of sound");
    Progress progress(p.frames, bars);
    std::vector<std::uint8_t> wav; // the sound of --video and --wav, made once
    const auto make_sound = [&] {
        if (!wav.empty()) return;
        std::int64_t made = 0;
        wav = soundtrack_wav(*sound, p.from, p.to, [&] {
            check();
            sound_progress.update(made++);
        });
        sound_progress.update(made);
        sound_progress.finish();
    };
    try {
        if (!a.y4m.empty())
            video = std::make_unique<Y4mWriter>(a.y4m, p.width, p.height, kFramesPerSecond,
                                                p.chroma, check);
        if (!a.video.empty())
            mp4 = std::make_unique<VideoExport>(
                ffmpeg, a.video, y4m_header(p.width, p.height, kFramesPerSecond, p.chroma),
                p.frames, check);
        if (mp4) {
            make_sound();
            mp4->send_sound(wav);
        }
        if (p.pictures) render_pictures(a, p, demo, video.get(), mp4.get(), interrupt, progress);
        if (mp4) mp4->finish(video_wait(*mp4, interrupt, progress));
        if (!a.wav.empty()) {
            progress.finish(); // the sound's bar on a line of its own
            make_sound();
            OutputFile out(a.wav, check);
            out.write(wav.data(), wav.size());
            out.commit();
        }
    } catch (const Interrupted& stop) {
        sound_progress.finish();
        progress.finish();
        video.reset(); // an unfinished video is removed, never left half-written
        mp4.reset();   // ffmpeg is killed and its file removed
        std::fprintf(stderr, "knot render: interrupted (signal %d); the frames written are whole\n",
                     stop.signal);
        return 128 + stop.signal;
    } catch (const std::exception&) {
        sound_progress.finish();
        progress.finish(); // the error goes on a line of its own
        throw;
    }
    if (video) video->commit();
    progress.finish();
    print_summary(a, p, video != nullptr);
    return 0;
}

} // namespace

void add_render_command(CLI::App& app, Registry& registry) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* sub = app.add_subcommand(
        "render", "Render the demo headless to PNG frames, a YUV4MPEG2 video, a WAV and/or an MP4");
    sub->footer("Writes DIR/frame_NNNNN.png (five digits: the frame number). Each file is written "
                "whole or\n"
                "not at all. Without --from/--to the whole demo (frames 0.." +
                std::to_string(demo_frame_count() - 1) + ", 50 per second) is rendered.");
    a->out_option =
        sub->add_option("--out", a->out, "directory for the PNG frames (created if missing)")
            ->type_name("DIR")
            ->default_str("out/frames");
    sub->add_option("--from", a->from, "first frame (default 0)")->type_name("FRAME");
    sub->add_option("--to", a->to, "last frame, inclusive (default: the demo's last frame)")
        ->type_name("FRAME");
    sub->add_option("--step", a->step, "render every N-th frame (default 1)")->type_name("N");
    CLI::Option* interp =
        sub->add_option("--interp", a->interp, "spline (each key's own interpolation) or linear")
            ->check(CLI::IsMember({"spline", "linear"}))
            ->default_str("spline");
    // --compare and --trail show both paths: an --interp with them would be silently ignored.
    CLI::Option* compare =
        sub->add_flag(
               "--compare", a->compare,
               "linear (left) and spline (right) side by side at full size, labelled: 640x212 "
               "frames (PNG and --y4m)")
            ->excludes(interp);
    CLI::Option* step = sub->get_option("--step");
    CLI::Option* every = sub->add_option("--every", a->every,
                                         "with --trail: overlay every N-th frame "
                                         "(default 10; the newest is --to)")
                             ->type_name("N");
    CLI::Option* trail =
        sub->add_flag(
               "--trail", a->trail,
               "one PNG, DIR/trail_FROM_TO.png (five digits each): an onion-skin trail of every "
               "N-th frame of "
               "--from..--to (older ghosts fainter), linear and spline side by side; at most " +
                   std::to_string(kMaxTrailFrames) + " frames")
            ->excludes(interp)
            ->excludes(compare)
            ->excludes(step);
    every->needs(trail);
    sub->add_flag("--falcon", a->falcon, "the Falcon look: RGB565, line-doubled half height");
    sub->add_option("--jobs", a->jobs,
                    "threads rendering and encoding frames, 1..256 (default: the cores, " +
                        std::to_string(default_jobs()) + " here)")
        ->type_name("N");
    sub->add_option("--tracks", a->tracks, kTracksOptionHelp)->type_name("FILE");
    add_texture_option(sub, a->textures);
    CLI::Option* y4m =
        sub->add_option("--y4m", a->y4m,
                        "also write a YUV4MPEG2 video to FILE (atomically), or to stdout for '-'; "
                        "with --y4m and no --out no PNG frames are written")
            ->type_name("FILE");
    sub->add_option("--wav", a->wav,
                    "also write the soundtrack of frames --from..--to (960 samples a frame, "
                    "48000 Hz 16-bit stereo) to FILE.wav, atomically, or to stdout for '-'; with "
                    "--wav and no --out no PNG frames are written")
        ->type_name("FILE.wav");
    sub->add_option("--music", a->music,
                    "the soundtrack from a music file instead of the demo's own synth: WAV, Ogg "
                    "Vorbis, or a MOD/XM/S3M/IT module (decoded to 48000 Hz stereo; silence after "
                    "its end; docs/music.md)")
        ->type_name("FILE");
    sub->add_option("--video", a->video,
                    "also write an MP4 (H.264 960x600, or 1920x636 with --compare: "
                    "nearest-neighbour 3x; AAC, 50 fps) of frames "
                    "--from..--to with their sound to FILE.mp4 (.m4v, .mov or .mkv: the name "
                    "chooses the container), atomically, through ffmpeg (Debian "
                    "package ffmpeg), or an MP4 to stdout for '-'; with --video and no --out no "
                    "PNG frames are written")
        ->type_name("FILE.mp4");
    sub->add_option(
           "--y4m-chroma", a->chroma,
           "chroma of the --y4m stream: 420jpeg (C420jpeg, default: playable H.264 from ffmpeg) "
           "or 444")
        ->check(CLI::IsMember({"444", "420jpeg"}))
        ->default_str("420jpeg")
        ->needs(y4m);
    // One still: no video, no sound, no frames to spread over threads.
    for (const char* name : {"--y4m", "--wav", "--video", "--music", "--y4m-chroma", "--jobs"})
        trail->excludes(sub->get_option(name));
    registry.add(sub, [a] { return run_render(*a); });
}

} // namespace knot::cli
