// The demo as the tools see it: its tracks, its scenes and one function that
// draws frame n. A frame is a pure function of (tracks, frame, options).
#pragma once

#include "engine/framebuffer.hpp"
#include "engine/texture.hpp"
#include "splines/fixed.hpp"
#include "splines/track.hpp"
#include "splines/track_file.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace knot {

struct RenderOptions {
    EvalMode mode = EvalMode::spline;
    bool falcon = false; // RGB565 + line-doubled half height, as the Falcon showed it
};

// A scene of the running order. Its frames follow from the order and the
// lengths in the scene table (effects/demo.cpp): first is the sum of the
// lengths before it.
struct SceneInfo {
    std::string name;
    Frame first = 0; // inclusive
    Frame last = 0;  // inclusive
};

// What a scene reads a track's values as. The file's q is free (its values
// are real units); the scenes convert to the engine format of the unit.
enum class Unit : std::uint8_t {
    angle,       // degrees in the file, binary angle units in the engine (an angle track)
    world,       // world units (positions, distances), Q12 in the engine
    factor,      // a plain multiplier (zoom, brightness, spacing), Q8 in the engine
    fraction,    // a blend weight (morph), Q12 in the engine
    pixels,      // screen pixels, whole pixels in the engine
    hertz,       // a frequency (the synth's filter cutoffs), whole Hz in the synth
    orientation, // yaw pitch roll or axis-angle keys in the file, a Q14 unit
                 // quaternion w x y z in the engine (an orientation track, dims 4)
};
const char* unit_name(Unit unit); // "degrees", "world units", ...

// A track the demo needs: its full name, dimension count, unit and the scene
// that reads it (empty for the demo-wide tracks). A track file must provide
// exactly these; the parser (demo_schema) and make_demo check against this
// one list, which is built from the scene table.
struct TrackRequirement {
    std::string name;
    int dims = 1;
    Unit unit = Unit::world;
    bool angle = false;       // unit == Unit::angle: the track's header says 'angle'
    bool orientation = false; // unit == Unit::orientation: its header says 'orientation'
    std::string scene;
    bool hud = false; // listed by demo_hud_tracks()
};

// The demo's default tracks, as track-file text compiled into the binary.
std::string_view default_tracks_text();
// The name the default tracks are reported under in errors and dumps.
inline constexpr const char* kDefaultTracksName = "<built-in demo.tracks>";

const std::vector<TrackRequirement>& demo_requirements();
// The requirements as the track-file parser's schema (names, dims, angle).
std::vector<TrackSpec> demo_schema();
const std::vector<SceneInfo>& demo_scenes();
Frame demo_frame_count();  // frames 0 .. demo_frame_count() - 1
int scene_at(Frame frame); // index into demo_scenes()

// A texture of a scene that the user may replace with a PNG (knot play and
// render --texture NAME=FILE.png): "tunnel.wall" is the tunnel scene's wall.
struct TextureSlot {
    std::string name;
    std::string what; // one line for --help
};
const std::vector<TextureSlot>& demo_texture_slots();
// Replacements by slot name; the slots not named keep the demo's own.
using UserTextures = std::map<std::string, Texture, std::less<>>;

// The demo bound to one set of tracks (indices resolved once; meshes built once).
struct Demo;
struct DemoDeleter {
    void operator()(Demo*) const;
};
using DemoPtr = std::unique_ptr<Demo, DemoDeleter>;

// Throws std::runtime_error when a required track is missing or mismatched,
// std::invalid_argument when `textures` names a slot the demo does not have.
DemoPtr make_demo(const TrackSet& tracks, const UserTextures& textures = {});
const TrackSet& demo_tracks(const Demo& demo);
// Replaces the demo's track of the same name (live editing), which must have
// the same dims and unit and be built; false (nothing changed) otherwise.
bool set_demo_track(Demo& demo, const Track& track);

// Draws frame n (clears first). Safe to call from several threads at once on
// different framebuffers.
void render_frame(const Demo& demo, Frame frame, const RenderOptions& options, Framebuffer& fb);

// The names of the tracks a HUD shows (camera zoom, position, object rotation...),
// marked in the scene table.
const std::vector<std::string>& demo_hud_tracks();

} // namespace knot
