// The torus benchmark scene: its geometry and a fingerprint of its frames,
// which must be the same bits on every compiler and optimisation level.
#include "engine/bench_scene.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;

namespace {

std::uint64_t fnv1a(const Framebuffer& fb) {
    std::uint64_t h = 1469598103934665603ull;
    for (Pixel p : fb.color)
        for (int s = 0; s < 32; s += 8) {
            h ^= (p >> s) & 255;
            h *= 1099511628211ull;
        }
    return h;
}

} // namespace

TEST_CASE("the torus bench scene is the specified one") {
    const TorusBench b = make_torus_bench();
    CHECK(b.mesh.triangles.size() == 4608);
    CHECK(b.view.kx == 618 * 100 * 16);
    CHECK(torus_bench_pose(0).rx == 0);
    CHECK(torus_bench_pose(1).rx == 237);     // 1.3 degrees = 236.66 binary units
    CHECK(torus_bench_pose(1).ry == 127);     // 0.7 degrees = 127.43
    CHECK(torus_bench_pose(360).rx == 85197); // 468 degrees = 85196.8
}

TEST_CASE("torus bench frames are bit-exact") {
    const TorusBench b = make_torus_bench();
    auto fb = std::make_unique<Framebuffer>();
    render_torus_bench(b, 0, *fb);
    long covered = 0;
    for (Pixel p : fb->color)
        covered += p != b.background;
    CHECK(covered == 19068);
    CHECK(fnv1a(*fb) == 3135459361678490599ull);
    render_torus_bench(b, 100, *fb);
    CHECK(fnv1a(*fb) == 16372044436442623622ull);
}
