// Scene 4: one mesh morphing cube -> sphere -> lumpy ball (the same topology,
// weight 0..2 from a track), checkered by a shademap (texture times the
// Gouraud light), turning in front of a dim plasma.
#include "effects/backdrop.hpp"
#include "effects/scene.hpp"
#include "effects/shapes.hpp"
#include "engine/render.hpp"
#include "engine/texture.hpp"

#include <algorithm>

namespace knot::fx {

namespace {

constexpr std::int32_t kHalf = 4710;   // Q12 half edge of the cube (1.15)
constexpr std::int32_t kRadius = 6144; // Q12 radius of the ball (1.5)
constexpr std::int32_t kLumps = 2048;  // Q12 height of the lumps (0.5)
constexpr int kGrid = 10;              // quads per cube face side

Palette make_palette() {
    constexpr Gradient<5> stops = {{{0, rgb(6, 8, 26)},
                                    {70, rgb(14, 52, 84)},
                                    {128, rgb(8, 12, 34)},
                                    {190, rgb(64, 18, 74)},
                                    {256, rgb(6, 8, 26)}}};
    Palette p{};
    for (int i = 0; i < 256; ++i)
        p[static_cast<std::size_t>(i)] = gradient_color(stops, i, 256);
    return p;
}

class MorphScene final : public Scene {
  public:
    explicit MorphScene(const Binder& bind)
        : cube_(make_cube(kHalf, kGrid)), ball_(spherify(cube_, kRadius)),
          lumpy_(make_lumpy(ball_, kRadius, kLumps)), palette_(make_palette()),
          // Eight checks across each cube face, carried onto the ball and the
          // lumps by the morph, which keeps the cube's texture coordinates.
          checks_(bind.texture("checks",
                               make_checker_texture(8, 5, rgb(255, 226, 196), rgb(190, 80, 60)))) {
        camera_.bind(bind);
        weight_ = bind("weight");
        rot_ = bind("rot");
        plasma_ = bind("plasma");
    }

    void render(const Sampler& s, Canvas& canvas) const override {
        const TrackValue phase = s.value(plasma_);
        draw_plasma(canvas.fb, canvas.rows(), phase[0], phase[1], palette_);
        const View view = make_view(camera_.camera(s), canvas.viewport);
        // 0..1: cube to ball; 1..2: ball to lumps (Q12).
        const std::int32_t w = std::clamp(s.scalar(weight_), 0, 2 * kMorphOne);
        // One blended mesh per render thread, reused from frame to frame, so a
        // frame allocates nothing once warm (render_frame runs on many threads).
        thread_local Mesh shape;
        if (w <= kMorphOne)
            morph(cube_, ball_, w, shape);
        else
            morph(ball_, lumpy_, w - kMorphOne, shape);
        ObjectTransform object;
        s.rotation(rot_, object);
        Style style;
        style.texture = TextureMap{&checks_, Mapping::uv, true, 1, 1}; // Gouraud: a shademap
        draw_mesh(canvas.fb, view, shape, object, canvas.light, style);
    }

  private:
    CameraTracks camera_;
    TrackRef weight_, rot_, plasma_;
    Mesh cube_, ball_, lumpy_;
    Palette palette_;
    Texture checks_;
};

} // namespace

std::unique_ptr<Scene> make_morph_scene(const Binder& bind) {
    return std::make_unique<MorphScene>(bind);
}

} // namespace knot::fx
