// The torus benchmark scene, fixed so that figures compare across runs.
#include "engine/bench_scene.hpp"

#include "engine/draw2d.hpp"

namespace knot {

TorusBench make_torus_bench(TorusLook look) {
    // Built once and shared: the style points at them.
    static const Texture xor_texture = make_xor_texture(8, rgb(20, 30, 90), rgb(255, 200, 120));
    static const Texture chrome = make_chrome_texture(8);
    TorusBench b;
    // Radii 1 and 0.4 in Q12 (0.4 rounds to 1638/4096).
    b.mesh = make_torus(kPosOne, (2 * kPosOne + 2) / 5, 96, 24);
    Camera cam;
    cam.position = {0, 0, -4 * kPosOne};
    cam.target = {0, 0, 0};
    cam.zoom = 618; // 1 / tan(22.5 degrees) = 2.41421 in Q8
    b.view = make_view(cam);
    b.light.direction = normalize_q14(Vec3{-1, 1, -2});
    b.light.ambient = 40;
    b.light.diffuse = 215;
    b.style.color = rgb(255, 176, 64);
    b.style.shading = Shading::gouraud;
    b.style.visibility = Visibility::depth_buffer;
    b.background = rgb(16, 16, 40);
    if (look != TorusLook::gouraud) {
        b.style.shading = Shading::flat;
        b.style.texture = look == TorusLook::textured
                              ? TextureMap{&xor_texture, Mapping::uv, true, 4, 1}
                              : TextureMap{&chrome, Mapping::environment, true, 1, 1};
    }
    return b;
}

ObjectTransform torus_bench_pose(int frame) {
    ObjectTransform o;
    // 1.3 and 0.7 degrees in binary angles: frame * 13 * 65536 / 3600.
    o.rx = static_cast<Angle>(floor_div(std::int64_t{frame} * 13 * kAngleTurn + 1800, 3600));
    o.ry = static_cast<Angle>(floor_div(std::int64_t{frame} * 7 * kAngleTurn + 1800, 3600));
    return o;
}

void render_torus_bench(const TorusBench& b, int frame, Framebuffer& fb) {
    clear(fb, b.background);
    draw_mesh(fb, b.view, b.mesh, torus_bench_pose(frame), b.light, b.style);
}

} // namespace knot
