// The tunnel: the classic demo flight down a texture-mapped tube, the camera
// riding a spline along its wiggling centre line, the walls melting into the
// dark ahead. Perspective-correct XOR texture, unlit, depth-cued.
#include "effects/scene.hpp"
#include "effects/shapes.hpp"
#include "engine/draw2d.hpp"
#include "engine/render.hpp"
#include "engine/texture.hpp"

namespace knot::fx {

namespace {

constexpr Pixel kDark = rgb(2, 0, 10);
// The walls are clear up to 5 units and gone by 30, so the tube's far end
// (and the jaggies of far texels) never show.
constexpr Fog kTunnelFog{5 * kPosOne, 30 * kPosOne, kDark};

class TunnelScene final : public Scene {
  public:
    explicit TunnelScene(const Binder& bind)
        : tube_(make_tunnel(2 * kPosOne, 130, 16)),
          texture_(bind.texture("wall", make_xor_texture(8, rgb(10, 20, 70), rgb(120, 230, 255)))) {
        camera_.bind(bind);
        camera_.roll = bind("camera.roll");
    }

    void render(const Sampler& s, Canvas& canvas) const override {
        clear(canvas.fb, kDark);
        const View view = make_view(camera_.camera(s), canvas.viewport);
        Style style;
        style.shading = Shading::flat; // the texture as it is: the fog does the depth
        style.fog = kTunnelFog;
        style.cull_back = true;
        style.texture = TextureMap{&texture_, Mapping::uv, true, 2, 1};
        draw_mesh(canvas.fb, view, tube_, ObjectTransform{}, canvas.light, style);
    }

  private:
    CameraTracks camera_;
    Mesh tube_;
    Texture texture_;
};

} // namespace

std::unique_ptr<Scene> make_tunnel_scene(const Binder& bind) {
    return std::make_unique<TunnelScene>(bind);
}

} // namespace knot::fx
