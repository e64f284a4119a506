// Scene 5, the finale: a trefoil knot (the demo's name) turning in a warp
// starfield, with a scroller along the bottom, before the last fade.
#include "effects/backdrop.hpp"
#include "effects/scene.hpp"
#include "effects/shapes.hpp"
#include "engine/draw2d.hpp"
#include "engine/render.hpp"

#include <string_view>

namespace knot::fx {

namespace {

// The trefoil: its centre line scaled by 0.575 units (Q12: it reaches 1.7
// units from the centre), a tube 0.315 units thick, 120 x 10 quads.
constexpr std::int32_t kKnotScale = 2355, kKnotTube = 1290;
constexpr int kKnotSegments = 120, kKnotSides = 10;
constexpr Gradient<3> kSky = {{{0, rgb(0, 0, 0)}, {150, rgb(4, 10, 30)}, {256, rgb(10, 26, 60)}}};
constexpr std::string_view kScroller =
    "KNOT  *  EVERY MOTION HERE IS A SPLINE  *  PRESS L TO SEE IT JERK  *  "
    "AFTER SONOLUMINESZENZ ON THE FALCON";

class FinaleScene final : public Scene {
  public:
    explicit FinaleScene(const Binder& bind)
        : knot_(make_trefoil(kKnotScale, kKnotTube, kKnotSegments, kKnotSides)) {
        camera_.bind(bind);
        rot_ = bind("knot.rot");
        travel_ = bind("stars.travel");
        scroll_ = bind("scroll");
        stars_.seed = 5;
        stars_.count = 420;
    }

    void render(const Sampler& s, Canvas& canvas) const override {
        fill_gradient(canvas.fb, canvas.rows(), kSky);
        const View view = make_view(camera_.camera(s), canvas.viewport);
        draw_starfield(canvas.fb, view, stars_, s.scalar(travel_));
        ObjectTransform object;
        s.rotation(rot_, object);
        Style style;
        style.color = rgb(110, 226, 255);
        draw_mesh(canvas.fb, view, knot_, object, canvas.light, style);

        // The scroller: 16 pixels high on the full screen; on the half-height
        // Falcon screen 8 (line doubling makes it 16 again, as on the Falcon).
        const int scale = canvas.rows() == kScreenH ? 2 : 1;
        const int y = canvas.rows() - canvas.rows() * 26 / kScreenH - 8 * scale;
        const int x = kScreenW - s.scalar(scroll_);
        draw_text(canvas.fb, x, y, kScroller, rgb(255, 236, 150), scale);
    }

  private:
    CameraTracks camera_;
    TrackRef rot_, travel_, scroll_;
    Mesh knot_;
    Starfield stars_;
};

} // namespace

std::unique_ptr<Scene> make_finale_scene(const Binder& bind) {
    return std::make_unique<FinaleScene>(bind);
}

} // namespace knot::fx
