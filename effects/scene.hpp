// What the scenes share: tracks bound once by name, one frame's samples in
// engine units, the target a scene draws into, and the scene interface.
// Internal to effects/ (the tools see only demo.hpp).
#pragma once

#include "effects/demo.hpp"
#include "engine/light.hpp"
#include "engine/transform.hpp"

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

namespace knot::fx {

// A track a scene reads, named relative to the scene ("camera.pos" in the
// title scene is the track title.camera.pos).
struct TrackNeed {
    std::string_view name;
    int dims = 1;
    Unit unit = Unit::world;
    bool hud = false; // the player's HUD shows it
};

// A texture a scene draws with that the user may replace (knot play and
// render --texture SCENE.NAME=FILE.png): its name within the scene and what
// it is, for --help and errors.
struct TextureNeed {
    std::string_view name;
    std::string_view what;
};

class Scene;
class Binder;

// One scene of the running order: everything the demo knows about it. The
// scene table (effects/demo.cpp) lists them in order; a new scene is one
// entry there (and its file).
struct SceneEntry {
    std::string_view name;
    Frame length = 0; // frames; the first frame follows from the entries before
    std::unique_ptr<Scene> (*make)(const Binder&);
    std::vector<TrackNeed> tracks;
    std::vector<TextureNeed> textures = {};
};
const std::vector<SceneEntry>& scene_table();

// The engine format a unit is read in: fractional bits (0 for angles, which
// are binary angle units whatever the file says).
int engine_q(Unit unit);

// A bound track: where it is, and the formats to convert between. A file's
// q is free, so every value a scene reads goes from the track's own q to the
// engine format of the unit its scene entry names.
struct TrackRef {
    int index = -1;
    int q = 0;        // the track's own fractional bits (0 for angle tracks)
    int engine_q = 0; // what the scene reads: engine_q(unit)
};

// Resolves a scene's track names against a validated TrackSet (make_demo
// checked every requirement first). A name the scene's entry does not list
// is a programming error: std::logic_error, which every test constructing
// the demo would show. The demo-wide tracks are bound with an empty prefix.
class Binder {
  public:
    Binder(const TrackSet& tracks, std::string_view prefix, const std::vector<TrackNeed>& needs)
        : tracks_(tracks), prefix_(prefix), needs_(needs) {}
    Binder(const TrackSet& tracks, const SceneEntry& scene, const UserTextures& textures)
        : tracks_(tracks), prefix_(scene.name), needs_(scene.tracks),
          texture_needs_(&scene.textures), textures_(&textures) {}
    TrackRef operator()(std::string_view name) const;
    // The user's texture for the scene's texture `name`, or `made` (the
    // scene's own) when there is none. A name the entry does not list is
    // std::logic_error, as for tracks.
    Texture texture(std::string_view name, Texture made) const;

  private:
    const TrackSet& tracks_;
    std::string_view prefix_;
    const std::vector<TrackNeed>& needs_;
    const std::vector<TextureNeed>* texture_needs_ = nullptr;
    const UserTextures* textures_ = nullptr;
};

// One frame's view of the tracks, each value converted from its track's q
// to the engine format of its unit (rounded to nearest, halves up, where the
// engine format is coarser).
class Sampler {
  public:
    Sampler(const TrackSet& tracks, Frame frame, EvalMode mode)
        : tracks_(tracks), frame_(frame), mode_(mode) {}

    Frame frame() const { return frame_; }
    // The same tracks at another frame (motion blur renders the frames before).
    Sampler at(Frame frame) const { return Sampler(tracks_, frame, mode_); }
    // Every dimension in the engine format.
    TrackValue value(TrackRef track) const;
    std::int32_t scalar(TrackRef track) const { return value(track)[0]; }
    // A 3D world track as a Q12 vector.
    Vec3 position(TrackRef track) const;
    // A 3D angle track as the rotation of an object.
    void rotation(TrackRef track, ObjectTransform& object) const;

  private:
    const TrackSet& tracks_;
    Frame frame_;
    EvalMode mode_;
};

// The tracks every scene's camera is made of.
struct CameraTracks {
    TrackRef pos, target, zoom, roll; // roll.index -1: no roll track
    void bind(const Binder& bind);    // the scene's camera.pos, camera.target, camera.zoom
    Camera camera(const Sampler& s) const;
};

// Where a scene draws: the framebuffer and the rows in use (100 in the
// Falcon's line-doubled mode, 200 otherwise), plus the demo-wide light.
struct Canvas {
    Framebuffer& fb;
    Viewport viewport;
    Light light;
    int rows() const { return viewport.height; }
};

class Scene {
  public:
    virtual ~Scene() = default;
    // Draws the whole frame (background first) into canvas.rows() rows.
    virtual void render(const Sampler& s, Canvas& canvas) const = 0;
};

std::unique_ptr<Scene> make_title_scene(const Binder& bind);
std::unique_ptr<Scene> make_torus_scene(const Binder& bind);
std::unique_ptr<Scene> make_sphere_flight_scene(const Binder& bind);
std::unique_ptr<Scene> make_morph_scene(const Binder& bind);
std::unique_ptr<Scene> make_tunnel_scene(const Binder& bind);
std::unique_ptr<Scene> make_chrome_scene(const Binder& bind);
std::unique_ptr<Scene> make_finale_scene(const Binder& bind);

} // namespace knot::fx
