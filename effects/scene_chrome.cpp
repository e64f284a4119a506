// Chrome: an environment-mapped torus tumbling while a chrome ball loops
// through its hole, with motion blur by feedback (its weight a track) over
// a dusky gradient.
#include "effects/backdrop.hpp"
#include "effects/scene.hpp"
#include "engine/draw2d.hpp"
#include "engine/feedback.hpp"
#include "engine/render.hpp"
#include "engine/texture.hpp"

#include <algorithm>
#include <memory>

namespace knot::fx {

namespace {

constexpr Gradient<4> kSky = {
    {{0, rgb(8, 6, 30)}, {120, rgb(40, 20, 70)}, {200, rgb(90, 40, 80)}, {256, rgb(20, 10, 30)}}};
// At most this many frames back (each costs a render): the blur track stays
// at or under 0.7, whose square already leaves older frames under half a
// level; heavier blur is cut off three frames back.
constexpr int kMaxTrail = 3;

class ChromeScene final : public Scene {
  public:
    explicit ChromeScene(const Binder& bind)
        : torus_(make_torus(5 * kPosOne / 2, kPosOne, 48, 20)), ball_(make_sphere(kPosOne, 24, 12)),
          map_(bind.texture("map", make_chrome_texture(8))) {
        camera_.bind(bind);
        rot_ = bind("torus.rot");
        ball_pos_ = bind("ball.pos");
        blur_ = bind("blur");
    }

    void render(const Sampler& s, Canvas& canvas) const override {
        // The blur weight 0..1 as Q8 (the track is a fraction, Q12 here).
        const std::int32_t w = std::clamp((s.scalar(blur_) + 8) >> 4, 0, kFactorOne);
        if (w == 0) {
            draw(s, canvas);
            return;
        }
        // The feedback recurrence from `depth` frames back: frame n - depth
        // first, then each newer frame over it with the older one blended in.
        const int depth = feedback_depth(w, kMaxTrail);
        thread_local std::unique_ptr<Framebuffer> fresh = std::make_unique<Framebuffer>();
        Canvas scratch{*fresh, canvas.viewport, canvas.light};
        draw(s.at(std::max<Frame>(0, s.frame() - depth)), canvas);
        for (int k = depth - 1; k >= 0; --k) {
            draw(s.at(std::max<Frame>(0, s.frame() - k)), scratch);
            blend_feedback(canvas.fb, *fresh, canvas.rows(), w);
        }
    }

  private:
    void draw(const Sampler& s, Canvas& canvas) const {
        fill_gradient(canvas.fb, canvas.rows(), kSky);
        canvas.fb.depth.fill(0);
        const View view = make_view(camera_.camera(s), canvas.viewport);
        Style style;
        style.shading = Shading::flat; // the map is the lighting
        style.texture = TextureMap{&map_, Mapping::environment, true, 1, 1};
        ObjectTransform torus;
        s.rotation(rot_, torus);
        draw_mesh(canvas.fb, view, torus_, torus, canvas.light, style);
        ObjectTransform ball;
        ball.position = s.position(ball_pos_);
        draw_mesh(canvas.fb, view, ball_, ball, canvas.light, style);
    }

    CameraTracks camera_;
    TrackRef rot_, ball_pos_, blur_;
    Mesh torus_, ball_;
    Texture map_;
};

} // namespace

std::unique_ptr<Scene> make_chrome_scene(const Binder& bind) {
    return std::make_unique<ChromeScene>(bind);
}

} // namespace knot::fx
