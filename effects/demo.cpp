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

// The running order: name, first and last frame (50 per second, 69 s in all).
const std::vector<SceneInfo> kScenes = {
    {"title", 0, 699}, {"torus", 700, 1449}, {"flight", 1450, 2199}, {"morph", 2200, 2899}, {"finale", 2900, 3449}};

// Every track the demo reads, in the order of demo.tracks.
const std::vector<TrackRequirement> kRequirements = {
    {"fade", 1, false},
    {"light.dir", 2, true},
    {"title.camera.pos", 3, false},
    {"title.camera.target", 3, false},
    {"title.camera.zoom", 1, false},
    {"title.letters.pos", 3, false},
    {"title.letters.rot", 3, true},
    {"title.letters.spread", 1, false},
    {"title.letters.twist", 1, true},
    {"title.stars.travel", 1, false},
    {"torus.camera.pos", 3, false},
    {"torus.camera.target", 3, false},
    {"torus.camera.zoom", 1, false},
    {"torus.pos", 3, false},
    {"torus.rot", 3, true},
    {"flight.camera.pos", 3, false},
    {"flight.camera.target", 3, false},
    {"flight.camera.roll", 1, true},
    {"flight.camera.zoom", 1, false},
    {"flight.rings.rot", 1, true},
    {"morph.weight", 1, false},
    {"morph.rot", 3, true},
    {"morph.camera.pos", 3, false},
    {"morph.camera.target", 3, false},
    {"morph.camera.zoom", 1, false},
    {"morph.plasma", 2, true},
    {"finale.camera.pos", 3, false},
    {"finale.camera.target", 3, false},
    {"finale.camera.zoom", 1, false},
    {"finale.knot.rot", 3, true},
    {"finale.stars.travel", 1, false},
    {"finale.scroll", 1, false},
};

const std::vector<std::string> kHudTracks = {"fade",          "light.dir",         "title.letters.rot",
                                             "torus.camera.zoom", "torus.rot",     "flight.camera.pos",
                                             "morph.weight",  "finale.knot.rot"};

std::string describe(const TrackRequirement& r) {
    return "dims=" + std::to_string(r.dims) + (r.angle ? " angle" : "");
}

} // namespace

struct Demo {
    TrackSet tracks;
    int fade = -1;
    int light = -1;
    std::vector<std::unique_ptr<fx::Scene>> scenes; // in running order
};

void DemoDeleter::operator()(Demo* demo) const { delete demo; }

const std::vector<TrackRequirement>& demo_requirements() { return kRequirements; }
const std::vector<SceneInfo>& demo_scenes() { return kScenes; }
Frame demo_frame_count() { return kScenes.back().last + 1; }
const std::vector<std::string>& demo_hud_tracks() { return kHudTracks; }

int scene_at(Frame frame) {
    const auto it = std::upper_bound(kScenes.begin(), kScenes.end(), frame,
                                     [](Frame f, const SceneInfo& s) { return f < s.first; });
    return std::max(0, static_cast<int>(it - kScenes.begin()) - 1);
}

DemoPtr make_demo(const TrackSet& tracks) {
    DemoPtr demo(new Demo);
    demo->tracks = tracks;
    for (const TrackRequirement& r : kRequirements) {
        const int index = demo->tracks.find(r.name);
        if (index < 0)
            throw std::runtime_error("the demo needs track '" + r.name + "' (" + describe(r) +
                                     "), which is missing");
        Track& t = demo->tracks.tracks[static_cast<std::size_t>(index)];
        if (t.dims != r.dims || t.angle != r.angle)
            throw std::runtime_error("track '" + r.name + "' has dims=" + std::to_string(t.dims) +
                                     (t.angle ? " angle" : "") + ", the demo needs " + describe(r));
        if (!t.built) build_track(t); // throws TrackError naming the track
    }
    const fx::Binder bind(demo->tracks);
    demo->fade = bind("fade");
    demo->light = bind("light.dir");
    demo->scenes.push_back(fx::make_title_scene(bind));
    demo->scenes.push_back(fx::make_torus_scene(bind));
    demo->scenes.push_back(fx::make_sphere_flight_scene(bind));
    demo->scenes.push_back(fx::make_morph_scene(bind));
    demo->scenes.push_back(fx::make_finale_scene(bind));
    return demo;
}

const TrackSet& demo_tracks(const Demo& demo) { return demo.tracks; }

void render_frame(const Demo& demo, Frame frame, const RenderOptions& options, Framebuffer& fb) {
    const fx::Sampler s(demo.tracks, frame, options.mode);
    fx::Canvas canvas{fb, Viewport{kScreenW, options.falcon ? kHalfHeight : kScreenH}, Light{}};
    // The light: yaw about y, then pitch up; (0, 0) points back at a camera on -z.
    const TrackValue light = s.raw(demo.light);
    const std::int64_t cp = cos_q14(light[1]);
    const auto horizontal = [cp](std::int32_t s) {
        return static_cast<std::int32_t>(round_shift(cp * s, kUnitShift));
    };
    canvas.light.direction = normalize_q14(
        Vec3{horizontal(sin_q14(light[0])), sin_q14(light[1]), horizontal(-cos_q14(light[0]))});
    canvas.light.ambient = 46;
    canvas.light.diffuse = 209;

    clear(fb, 0);
    demo.scenes[static_cast<std::size_t>(scene_at(frame))]->render(s, canvas);
    fx::apply_fade(fb, canvas.rows(), s.scalar(demo.fade));
    if (options.falcon) {
        line_double(fb);
        apply_falcon_look(fb);
    }
}

void render_compare(const Demo& demo, Frame frame, bool falcon, Framebuffer& fb) {
    // Each version at full size, then halved (2x2 box filter) side by side.
    const auto half = std::make_unique<Framebuffer>();
    clear(fb, 0);
    constexpr int kTop = (kScreenH - kScreenH / 2) / 2;
    for (int side = 0; side < 2; ++side) {
        const RenderOptions options{side == 0 ? EvalMode::linear : EvalMode::spline, falcon};
        render_frame(demo, frame, options, *half);
        const int x0 = side * (kScreenW / 2);
        for (int y = 0; y < kScreenH / 2; ++y)
            for (int x = 0; x < kScreenW / 2; ++x) {
                const std::size_t i = static_cast<std::size_t>(2 * y * kScreenW + 2 * x);
                const Pixel q[4] = {half->color[i], half->color[i + 1], half->color[i + kScreenW],
                                    half->color[i + kScreenW + 1]};
                auto avg = [&](int shift) {
                    int sum = 2;
                    for (Pixel p : q) sum += static_cast<int>((p >> shift) & 255u);
                    return sum >> 2;
                };
                fb.color[static_cast<std::size_t>((kTop + y) * kScreenW + x0 + x)] = rgb(avg(16), avg(8), avg(0));
            }
        const std::string_view label = side == 0 ? "LINEAR" : "SPLINE";
        draw_text(fb, x0 + (kScreenW / 2 - text_width(label)) / 2, kTop - 14, label,
                  side == 0 ? rgb(255, 150, 120) : rgb(150, 255, 170));
    }
}

} // namespace knot
