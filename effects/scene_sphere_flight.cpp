// Scene 3: a flight along a curved camera path inside a checkered sphere
// (its inside faces lit by a headlight), past golden rings that spin, with
// the far walls sinking into a dark blue haze.
#include "effects/scene.hpp"
#include "effects/shapes.hpp"
#include "engine/render.hpp"

#include <array>

namespace knot::fx {

namespace {

constexpr int kSegments = 32, kRings = 16;
constexpr std::int32_t kRadius = QPos::of(20); // Q12
constexpr std::array<Pixel, 2> kWallColors = {rgb(80, 160, 255), rgb(24, 44, 130)};
constexpr Pixel kRingColor = rgb(255, 206, 90);
// The walls are 6 to 34 units from the camera along its path: those within
// 12 stay crisp, the far side of the sphere is mostly haze. The rings share
// the fog, so a far ring sinks into the haze with the wall behind it.
constexpr Fog kHaze{QPos::of(12), QPos::of(40), rgb(6, 10, 44)};
// Where the rings float (Q12); constants, like the sphere itself.
constexpr std::array<Vec3, 6> kRingSpots = {{{QPos::of(7), QPos::of(1), QPos::of(-9)},
                                             {QPos::of(10), QPos::of(-2), QPos::of(3)},
                                             {QPos::of(2), QPos::of(-6), QPos::of(11)},
                                             {QPos::of(-9), QPos::of(3), QPos::of(7)},
                                             {QPos::of(-11), QPos::of(-2), QPos::of(-2)},
                                             {QPos::of(-3), QPos::of(2), QPos::of(-12)}}};

class FlightScene final : public Scene {
  public:
    explicit FlightScene(const Binder& bind)
        : walls_(checker_split(make_sphere(kRadius, kSegments, kRings, Faces::inside), kSegments,
                               kRings)),
          ring_(make_torus(QPos::ratio(7, 4), 900, 24, 8)) {
        camera_.bind(bind);
        camera_.roll = bind("camera.roll");
        rings_rot_ = bind("rings.rot");
    }

    void render(const Sampler& s, Canvas& canvas) const override {
        const View view = make_view(camera_.camera(s), canvas.viewport);
        // A headlight: the walls facing the camera are brightest. The third
        // row of the view rotation is the camera's forward axis in world space.
        Light head;
        head.direction = {-view.rotation.m[2][0], -view.rotation.m[2][1], -view.rotation.m[2][2]};
        head.ambient = 24;
        head.diffuse = 231;
        for (std::size_t k = 0; k < walls_.size(); ++k) {
            Style style;
            style.color = kWallColors[k];
            style.fog = kHaze;
            draw_mesh(canvas.fb, view, walls_[k], ObjectTransform{}, head, style);
        }
        const Angle spin = s.scalar(rings_rot_);
        for (std::size_t i = 0; i < kRingSpots.size(); ++i) {
            ObjectTransform ring;
            ring.position = kRingSpots[i];
            const auto phase = static_cast<Angle>(i) * (kAngleTurn / 6);
            ring.rx = spin + phase;
            ring.ry = (i % 2 == 0 ? spin : -spin) / 2 + phase;
            Style style;
            style.color = kRingColor;
            style.fog = kHaze;
            draw_mesh(canvas.fb, view, ring_, ring, canvas.light, style);
        }
    }

  private:
    CameraTracks camera_;
    TrackRef rings_rot_;
    std::array<Mesh, 2> walls_;
    Mesh ring_;
};

} // namespace

std::unique_ptr<Scene> make_sphere_flight_scene(const Binder& bind) {
    return std::make_unique<FlightScene>(bind);
}

} // namespace knot::fx
