// The demo as the tools see it: its tracks, its scenes and one function that
// draws frame n. A frame is a pure function of (tracks, frame, options).
#pragma once

#include "engine/framebuffer.hpp"
#include "splines/fixed.hpp"
#include "splines/track.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace knot {

struct RenderOptions {
    EvalMode mode = EvalMode::spline;
    bool falcon = false; // RGB565 + line-doubled half height, as the Falcon showed it
};

struct SceneInfo {
    std::string name;
    Frame first = 0; // inclusive
    Frame last = 0;  // inclusive
};

// A track the demo needs: its name, dimension count and unit. A track file
// must provide exactly these (the parser reports unknown, missing and
// mismatched tracks against this list).
struct TrackRequirement {
    std::string name;
    int dims = 1;
    bool angle = false;
};

// The demo's default tracks, as track-file text compiled into the binary.
std::string_view default_tracks_text();
// The name the default tracks are reported under in errors and dumps.
inline constexpr const char* kDefaultTracksName = "<built-in demo.tracks>";

const std::vector<TrackRequirement>& demo_requirements();
const std::vector<SceneInfo>& demo_scenes();
Frame demo_frame_count(); // frames 0 .. demo_frame_count() - 1
int scene_at(Frame frame); // index into demo_scenes()

// The demo bound to one set of tracks (indices resolved once; meshes built once).
struct Demo;
struct DemoDeleter {
    void operator()(Demo*) const;
};
using DemoPtr = std::unique_ptr<Demo, DemoDeleter>;

// Throws std::runtime_error when a required track is missing or mismatched.
DemoPtr make_demo(const TrackSet& tracks);
const TrackSet& demo_tracks(const Demo& demo);

// Draws frame n (clears first). Safe to call from several threads at once on
// different framebuffers.
void render_frame(const Demo& demo, Frame frame, const RenderOptions& options, Framebuffer& fb);

// Linear on the left half, spline on the right half, each labelled.
void render_compare(const Demo& demo, Frame frame, bool falcon, Framebuffer& fb);

// The names of the tracks a HUD shows (camera zoom, position, object rotation...).
const std::vector<std::string>& demo_hud_tracks();

} // namespace knot
