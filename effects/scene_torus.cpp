// Scene 2, the article's own example: a Gouraud-shaded torus turning above a
// checkered floor while the camera zooms between 2 and 4.
#include "effects/backdrop.hpp"
#include "effects/scene.hpp"
#include "effects/shapes.hpp"
#include "engine/raster.hpp"
#include "engine/render.hpp"

#include <algorithm>

namespace knot::fx {

namespace {

// The sky: deep blue at the top, a glow at the horizon, dark below it.
constexpr Pixel kZenith = rgb(6, 8, 34), kSkyLow = rgb(40, 28, 92), kGlow = rgb(130, 64, 124),
                kBelow = rgb(20, 8, 30);
// The torus: radii 1 and 0.4 units (Q12), 48 x 20 quads.
constexpr std::int32_t kMajor = kPosOne, kMinor = 1638;
constexpr int kTorusSegments = 48, kTorusRings = 20;
constexpr std::int32_t kFloorY = QPos::ratio(-7, 4); // 1.75 units below the torus
constexpr int kFloorCells = 16;                      // per side
constexpr std::int32_t kCell = QPos::of(5);          // Q12
constexpr std::array<Pixel, 2> kFloorColors = {rgb(70, 40, 120), rgb(24, 12, 48)};
// The floor's far edge is about 45 units from the camera: from 8 units out
// the checker fades toward the horizon's glow and has melted into it by 42,
// so the floor has no hard edge against the sky.
constexpr Fog kFloorFog{QPos::of(8), QPos::of(42), kGlow};

// A floor of kFloorCells^2 squares facing up, split by checker parity.
std::array<Mesh, 2> make_floor() {
    std::array<Mesh, 2> floor;
    const std::int32_t half = kFloorCells * kCell / 2;
    for (int i = 0; i < kFloorCells; ++i)
        for (int j = 0; j < kFloorCells; ++j) {
            Mesh& m = floor[static_cast<std::size_t>((i + j) & 1)];
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            const std::int32_t x0 = -half + i * kCell, z0 = -half + j * kCell;
            for (const auto& [dx, dz] : {std::pair{0, 0}, {kCell, 0}, {kCell, kCell}, {0, kCell}}) {
                m.positions.push_back({x0 + dx, kFloorY, z0 + dz});
                m.normals.push_back({0, kUnit, 0});
            }
            add_triangle(m, base, base + 1, base + 2);
            add_triangle(m, base, base + 2, base + 3);
        }
    for (Mesh& m : floor)
        compute_face_normals(m);
    return floor;
}

// The horizon's row follows the camera: project a point far away, level
// with the eye, straight ahead. The glow holds for a while below it: the
// strip of sky between the horizon and the floor's far edge, which the fog
// turns to the glow colour, then reads as one band with the edge.
Gradient<6> sky(const View& view, const Camera& camera) {
    const Vec3 ahead = camera.target - camera.position;
    const Vec3 level = normalize_q14(Vec3{ahead.x, 0, ahead.z});
    std::int32_t at = 128;
    if (!(level == Vec3{})) {
        const Vec3 far = view.rotation * Vec3{level.x * 64, 0, level.z * 64}; // 256 units (Q12)
        if (far.z > kMinNear) {
            const ScreenPoint p = project(view, far);
            at = static_cast<std::int32_t>(std::clamp<std::int64_t>(
                std::int64_t{p.y} * 256 / (std::int64_t{view.viewport.height} * kSubpixel), 24,
                232));
        }
    }
    return {{{0, kZenith},
             {at - 24, kSkyLow},
             {at, kGlow},
             {at + 16, kGlow},
             {std::min(at + 40, 255), kBelow},
             {256, kBelow}}};
}

class TorusScene final : public Scene {
  public:
    explicit TorusScene(const Binder& bind)
        : torus_(make_torus(kMajor, kMinor, kTorusSegments, kTorusRings)), floor_(make_floor()) {
        camera_.bind(bind);
        pos_ = bind("pos");
        rot_ = bind("rot");
    }

    void render(const Sampler& s, Canvas& canvas) const override {
        const Camera camera = camera_.camera(s);
        const View view = make_view(camera, canvas.viewport);
        fill_gradient(canvas.fb, canvas.rows(), sky(view, camera));
        for (std::size_t k = 0; k < floor_.size(); ++k) {
            Style style;
            style.color = kFloorColors[k];
            style.shading = Shading::flat;
            style.fog = kFloorFog;
            draw_mesh(canvas.fb, view, floor_[k], ObjectTransform{}, canvas.light, style);
        }
        ObjectTransform object;
        object.position = s.position(pos_);
        s.rotation(rot_, object);
        Style style;
        style.color = rgb(255, 132, 48);
        draw_mesh(canvas.fb, view, torus_, object, canvas.light, style);
    }

  private:
    CameraTracks camera_;
    TrackRef pos_, rot_;
    Mesh torus_;
    std::array<Mesh, 2> floor_;
};

} // namespace

std::unique_ptr<Scene> make_torus_scene(const Binder& bind) {
    return std::make_unique<TorusScene>(bind);
}

} // namespace knot::fx
