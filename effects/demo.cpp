// The demo's running order, its track requirements and binding, and the
// frame function: background and objects by the scene, then the fade or
// flash of the transitions, then (optionally) the Falcon look.
#include "effects/demo.hpp"

#include "effects/backdrop.hpp"
#include "effects/scene.hpp"
#include "engine/draw2d.hpp"
#include "engine/falcon.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace knot {

namespace {

constexpr Unit A = Unit::angle, W = Unit::world, F = Unit::factor;
// The demo-wide light: 0..255 intensities, ambient + diffuse = 255 so that a
// face turned to the light is lit to its full colour.
constexpr int kAmbient = 46, kDiffuse = 209;

constexpr bool HUD = true; // the player's HUD shows this track

// The running order, 50 frames a second: one entry per scene with its length
// and every track it reads (dims and unit). Each scene's frames follow from
// the lengths before it; demo.tracks keys each scene's tracks on those frames
// (a test checks that every scene's tracks start on its first frame and end on
// its last, so a change of length here shows up there).
const std::vector<fx::SceneEntry>& table() {
    static const std::vector<fx::SceneEntry> entries = {
        {"title",
         700,
         fx::make_title_scene,
         {{"camera.pos", 3, W},
          {"camera.target", 3, W},
          {"camera.zoom", 1, F},
          {"letters.pos", 3, W},
          {"letters.rot", 3, A, HUD},
          {"letters.spread", 1, F},
          {"letters.twist", 1, A},
          {"stars.travel", 1, W}}},
        {"torus",
         750,
         fx::make_torus_scene,
         {{"camera.pos", 3, W},
          {"camera.target", 3, W},
          {"camera.zoom", 1, F, HUD},
          {"pos", 3, W},
          {"rot", 3, A, HUD}}},
        {"flight",
         750,
         fx::make_sphere_flight_scene,
         {{"camera.pos", 3, W, HUD},
          {"camera.target", 3, W},
          {"camera.roll", 1, A},
          {"camera.zoom", 1, F},
          {"rings.rot", 1, A}}},
        {"morph",
         700,
         fx::make_morph_scene,
         {{"weight", 1, Unit::fraction, HUD},
          {"rot", 4, Unit::orientation, HUD},
          {"camera.pos", 3, W},
          {"camera.target", 3, W},
          {"camera.zoom", 1, F},
          {"plasma", 2, A}},
         {{"checks",
           "the morphing object's checkers, lit (a shademap), once across each cube face"}}},
        {"tunnel",
         700,
         fx::make_tunnel_scene,
         {{"camera.pos", 3, W, HUD},
          {"camera.target", 3, W},
          {"camera.roll", 1, A, HUD},
          {"camera.zoom", 1, F}},
         {{"wall", "the tunnel's wall, unlit and fogged, twice around and once along its length"}}},
        {"chrome",
         600,
         fx::make_chrome_scene,
         {{"camera.pos", 3, W},
          {"camera.target", 3, W},
          {"camera.zoom", 1, F},
          {"torus.rot", 3, A, HUD},
          {"ball.pos", 3, W},
          {"blur", 1, Unit::fraction, HUD}},
         {{"map", "the chrome torus and ball's sphere map (its centre faces the viewer)"}}},
        {"finale",
         550,
         fx::make_finale_scene,
         {{"camera.pos", 3, W},
          {"camera.target", 3, W},
          {"camera.zoom", 1, F},
          {"knot.rot", 3, A, HUD},
          {"stars.travel", 1, W},
          {"scroll", 1, Unit::pixels}}},
    };
    return entries;
}

// The tracks every scene shares: read by render_frame itself, and the
// soundtrack's voice parameters (effects/demo.score reads them by name).
const std::vector<fx::TrackNeed> kDemoWideTracks = {{"fade", 1, F, HUD},
                                                    {"light.dir", 2, A, HUD},
                                                    {"music.volume", 1, F},
                                                    {"music.bass.cutoff", 1, Unit::hertz},
                                                    {"music.pad.cutoff", 1, Unit::hertz},
                                                    {"music.lead.cutoff", 1, Unit::hertz},
                                                    {"music.arp.pw", 1, Unit::fraction}};

std::vector<SceneInfo> make_scene_infos() {
    std::vector<SceneInfo> out;
    Frame first = 0;
    for (const fx::SceneEntry& e : table()) {
        out.push_back({std::string(e.name), first, first + e.length - 1});
        first += e.length;
    }
    return out;
}

std::vector<TrackRequirement> make_requirements() {
    std::vector<TrackRequirement> out;
    const auto add = [&](std::string name, const fx::TrackNeed& t, std::string_view scene) {
        out.push_back({std::move(name), t.dims, t.unit, t.unit == Unit::angle,
                       t.unit == Unit::orientation, std::string(scene), t.hud});
    };
    for (const fx::TrackNeed& t : kDemoWideTracks)
        add(std::string(t.name), t, "");
    for (const fx::SceneEntry& e : table())
        for (const fx::TrackNeed& t : e.tracks)
            add(std::string(e.name) + "." + std::string(t.name), t, e.name);
    return out;
}

const std::vector<SceneInfo>& scenes() {
    static const std::vector<SceneInfo> infos = make_scene_infos();
    return infos;
}

std::string describe(const TrackRequirement& r) {
    return "dims=" + std::to_string(r.dims) + (r.angle ? " angle" : "") +
           (r.orientation ? " orientation" : "");
}

} // namespace

struct Demo {
    TrackSet tracks;
    fx::TrackRef fade, light;
    std::vector<std::unique_ptr<fx::Scene>> scenes; // in running order
};

void DemoDeleter::operator()(Demo* demo) const {
    delete demo;
}

namespace fx {
const std::vector<SceneEntry>& scene_table() {
    return table();
}
} // namespace fx

const char* unit_name(Unit unit) {
    switch (unit) {
    case Unit::angle:
        return "degrees";
    case Unit::world:
        return "world units";
    case Unit::factor:
        return "factor";
    case Unit::fraction:
        return "fraction";
    case Unit::pixels:
        return "pixels";
    case Unit::hertz:
        return "Hz";
    case Unit::orientation:
        return "orientation";
    }
    return "?";
}

const std::vector<TrackRequirement>& demo_requirements() {
    static const std::vector<TrackRequirement> requirements = make_requirements();
    return requirements;
}

std::vector<TrackSpec> demo_schema() {
    std::vector<TrackSpec> schema;
    for (const TrackRequirement& r : demo_requirements())
        schema.push_back({r.name, r.dims, r.angle, r.orientation});
    return schema;
}
const std::vector<SceneInfo>& demo_scenes() {
    return scenes();
}
Frame demo_frame_count() {
    return scenes().back().last + 1;
}
const std::vector<std::string>& demo_hud_tracks() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const TrackRequirement& r : demo_requirements())
            if (r.hud) out.push_back(r.name);
        return out;
    }();
    return names;
}

int scene_at(Frame frame) {
    const std::vector<SceneInfo>& all = scenes();
    const auto it = std::upper_bound(all.begin(), all.end(), frame,
                                     [](Frame f, const SceneInfo& s) { return f < s.first; });
    return std::max(0, static_cast<int>(it - all.begin()) - 1);
}

const std::vector<TextureSlot>& demo_texture_slots() {
    static const std::vector<TextureSlot> slots = [] {
        std::vector<TextureSlot> out;
        for (const fx::SceneEntry& e : table())
            for (const fx::TextureNeed& t : e.textures)
                out.push_back(
                    {std::string(e.name) + "." + std::string(t.name), std::string(t.what)});
        return out;
    }();
    return slots;
}

DemoPtr make_demo(const TrackSet& tracks, const UserTextures& textures) {
    const std::vector<TextureSlot>& slots = demo_texture_slots();
    // An entry, not a structured binding: clang 14 cannot capture a binding in a lambda.
    for (const auto& entry : textures) {
        const std::string& name = entry.first;
        if (std::none_of(slots.begin(), slots.end(),
                         [&](const TextureSlot& t) { return t.name == name; }))
            throw std::invalid_argument("the demo has no texture '" + name + "'");
    }
    DemoPtr demo(new Demo);
    demo->tracks = tracks;
    for (const TrackRequirement& r : demo_requirements()) {
        const int index = demo->tracks.find(r.name);
        if (index < 0)
            throw std::runtime_error("the demo needs track '" + r.name + "' (" + describe(r) +
                                     "), which is missing");
        Track& t = demo->tracks.tracks[static_cast<std::size_t>(index)];
        if (t.dims != r.dims || t.angle != r.angle || t.orientation != r.orientation)
            throw std::runtime_error("track '" + r.name + "' has dims=" + std::to_string(t.dims) +
                                     (t.angle ? " angle" : "") +
                                     (t.orientation ? " orientation" : "") + ", the demo needs " +
                                     describe(r));
        if (!t.built) build_track(t); // throws TrackError naming the track
    }
    const fx::Binder bind(demo->tracks, "", kDemoWideTracks);
    demo->fade = bind("fade");
    demo->light = bind("light.dir");
    for (const fx::SceneEntry& e : table())
        demo->scenes.push_back(e.make(fx::Binder(demo->tracks, e, textures)));
    return demo;
}

const TrackSet& demo_tracks(const Demo& demo) {
    return demo.tracks;
}

bool set_demo_track(Demo& demo, const Track& track) {
    const int i = demo.tracks.find(track.name);
    if (i < 0 || !track.built) return false;
    Track& t = demo.tracks.tracks[static_cast<std::size_t>(i)];
    if (t.dims != track.dims || t.angle != track.angle) return false;
    t = track; // the scenes hold indices into the set, which stay valid
    return true;
}

void render_frame(const Demo& demo, Frame frame, const RenderOptions& options, Framebuffer& fb) {
    const fx::Sampler s(demo.tracks, frame, options.mode);
    fx::Canvas canvas{fb, Viewport{kScreenW, options.falcon ? kHalfHeight : kScreenH}, Light{}};
    // The light: yaw about y, then pitch up; (0, 0) points back at a camera on -z.
    const TrackValue light = s.value(demo.light);
    const std::int64_t cp = cos_q14(light[1]);
    const auto horizontal = [cp](std::int32_t s) {
        return static_cast<std::int32_t>(round_shift(cp * s, kUnitShift));
    };
    canvas.light.direction = normalize_q14(
        Vec3{horizontal(sin_q14(light[0])), sin_q14(light[1]), horizontal(-cos_q14(light[0]))});
    canvas.light.ambient = kAmbient;
    canvas.light.diffuse = kDiffuse;

    clear(fb, 0);
    demo.scenes[static_cast<std::size_t>(scene_at(frame))]->render(s, canvas);
    fx::apply_fade(fb, canvas.rows(), s.scalar(demo.fade));
    if (options.falcon) {
        line_double(fb);
        apply_falcon_look(fb);
    }
}

} // namespace knot
