// Scene 1, the title: the extruded letters K N O T fly in out of a warp
// starfield, spread apart and twisted, lock together as a word, sway, and
// turn away toward the viewer.
#include "effects/backdrop.hpp"
#include "effects/scene.hpp"
#include "engine/letters.hpp"
#include "engine/render.hpp"

#include <array>

namespace knot::fx {

namespace {

constexpr std::int32_t kPixel = 1100;   // Q12 size of one font pixel: a letter is ~1.9 units wide
constexpr std::int32_t kDepth = 3277;   // Q12: 0.8 units deep
constexpr std::int32_t kSpacing = 9830; // Q12: 2.4 units from letter to letter
constexpr std::array<char, 4> kWord = {'K', 'N', 'O', 'T'};
constexpr std::array<Pixel, 4> kColors = {rgb(255, 214, 120), rgb(255, 176, 96), rgb(250, 136, 112),
                                          rgb(228, 112, 160)};
constexpr Gradient<3> kSky = {{{0, rgb(0, 0, 6)}, {160, rgb(8, 6, 28)}, {256, rgb(30, 10, 44)}}};

class TitleScene final : public Scene {
  public:
    explicit TitleScene(const Binder& bind) {
        camera_.bind(bind);
        pos_ = bind("letters.pos");
        rot_ = bind("letters.rot");
        spread_ = bind("letters.spread");
        twist_ = bind("letters.twist");
        travel_ = bind("stars.travel");
        for (std::size_t i = 0; i < kWord.size(); ++i)
            letters_[i] = make_text_mesh(std::string_view(&kWord[i], 1), kPixel, kDepth);
        stars_.seed = 11;
    }

    void render(const Sampler& s, Canvas& canvas) const override {
        fill_gradient(canvas.fb, canvas.rows(), kSky);
        const View view = make_view(camera_.camera(s), canvas.viewport);
        draw_starfield(canvas.fb, view, stars_, s.scalar(travel_));

        ObjectTransform word;
        s.rotation(rot_, word);
        const Vec3 centre = s.position(pos_);
        const std::int64_t spread =
            std::int64_t{kFactorOne} + s.scalar(spread_); // Q8 scale of the spacing
        const Angle twist = s.scalar(twist_);
        const Mat3 turn = rotation_xyz(word.rx, word.ry, word.rz);
        for (std::size_t i = 0; i < letters_.size(); ++i) {
            // Letter i sits (i - 1.5) spacings from the centre, in doubled units.
            const std::int64_t slot = 2 * static_cast<std::int64_t>(i) - 3;
            const auto x = static_cast<std::int32_t>(slot * kSpacing * spread / (2 * kFactorOne));
            ObjectTransform letter = word;
            letter.position = centre + turn * Vec3{x, 0, 0};
            letter.ry = wrap_angle(std::int64_t{word.ry} + slot * twist / 2);
            Style style;
            style.color = kColors[i];
            draw_mesh(canvas.fb, view, letters_[i], letter, canvas.light, style);
        }
    }

  private:
    CameraTracks camera_;
    TrackRef pos_, rot_, spread_, twist_, travel_;
    std::array<Mesh, 4> letters_;
    Starfield stars_;
};

} // namespace

std::unique_ptr<Scene> make_title_scene(const Binder& bind) {
    return std::make_unique<TitleScene>(bind);
}

} // namespace knot::fx
