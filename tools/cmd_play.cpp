// `knot play`: the demo in an SDL2 window. The options live here so that
// `knot play --help` works in builds without the player.
#include "engine/atomic_file.hpp"
#include "splines/shown_path.hpp"
#include "tools/commands.hpp"
#include "tools/music_file.hpp"
#include "tools/parse_args.hpp"
#include "tools/player.hpp"
#include "tools/rocket_client.hpp"
#include "tools/user_textures.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace knot::cli {

namespace {

int run_play(const PlayArgs& args) {
    // A music file that cannot be played fails here, before any window opens;
    // the player's own make_soundtrack then finds it already decoded.
    if (!args.music.empty())
        std::fprintf(stderr, "knot play: music %s\n", load_music(args.music)->summary.c_str());
#if defined(KNOT_HAVE_PLAYER)
    return run_player(args);
#else
    (void)args;
    std::fprintf(stderr,
                 "knot: this knot was built without the SDL2 player (KNOT_BUILD_PLAYER=OFF); "
                 "use `knot render` to write the frames to PNG\n");
    return 1;
#endif
}

} // namespace

void add_play_command(CLI::App& app, Registry& registry) {
    auto a = std::make_shared<PlayArgs>();
    auto scale = std::make_shared<std::string>("3");
    auto frames = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "play", "Play the demo and its sound in a window (SDL2), 50 frames a second");
    sub->footer(
        "Keys: Space pause, Left/Right seek one second, comma/period step one frame, L "
        "linear/spline,\n"
        "F Falcon look, S screenshot (out/screenshots/knot_NNNNN.png, or under --shots), R reload "
        "the\n"
        "track file (also reloaded by itself when it changes on disk), H HUD, F11 fullscreen, Esc "
        "quit.\n"
        "The audio device is the clock; with none (or SDL_AUDIODRIVER=dummy) it plays silently\n"
        "at 50 Hz.\n"
        "Without a display, use `knot render`.");
    sub->add_option("--interp", a->interp, "spline or linear at the start (L toggles)")
        ->check(CLI::IsMember({"spline", "linear"}))
        ->default_str("spline");
    sub->add_flag("--falcon", a->falcon, "start with the Falcon look (F toggles)");
    sub->add_option("--scale", *scale, "integer window scale 1..16 (default 3)")->type_name("K");
    sub->add_option("--tracks", a->tracks,
                    "a track file to play (watched and reloaded when it changes; the tracks it "
                    "lacks stay built in)")
        ->type_name("FILE");
    sub->add_option("--shots", a->shots,
                    "folder for S's screenshots (default out/screenshots, created on the first S)")
        ->type_name("DIR");
    sub->add_option(
           "--music", a->music,
           "play a music file instead of the demo's own synth: WAV, Ogg Vorbis, or a MOD/XM/S3M/IT "
           "module (checked before the window opens; docs/music.md)")
        ->type_name("FILE");
    sub->add_option("--frames", *frames,
                    "quit once N frames have been shown (for smoke tests): each demo frame once, a "
                    "paused one once a frame period")
        ->type_name("N");
    sub->add_option(
           "--rocket", a->rocket,
           "follow a GNU Rocket editor at [HOST:]PORT (default host 127.0.0.1, Rocket's port "
           "1338): its keys, rows, pause and save (docs/rocket.md)")
        ->type_name("[HOST:]PORT");
    add_texture_option(sub, a->texture_specs);
    registry.add(sub, [a, scale, frames] {
        a->scale = static_cast<int>(parse_int(*scale, 1, 16, "--scale"));
        RocketAddress address;
        std::string why;
        if (!a->rocket.empty() && !parse_rocket_address(a->rocket, address, why))
            throw UsageError("--rocket: " + why);
        if (!frames->empty()) a->frames = parse_int(*frames, 1, 1000000000, "--frames");
        // A --shots that cannot become a folder is told now, not at the first S.
        if (!a->shots.empty())
            if (const std::string why = folder_blocker(a->shots); !why.empty())
                throw std::runtime_error("--shots " + shown_path(a->shots) + ": " + why);
        a->textures = load_user_textures(a->texture_specs); // before the window opens
        return run_play(*a);
    });
}

} // namespace knot::cli
