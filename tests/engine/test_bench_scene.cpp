// The torus benchmark scene: its specified geometry, and its frames' coverage
// checked against the independent reference edge test (raster_reference.hpp)
// rather than against hashes of its own earlier output.
#include "engine/bench_scene.hpp"
#include "raster_reference.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <memory>
#include <vector>

using namespace knot;

TEST_CASE("the torus bench scene is the specified one") {
    const TorusBench b = make_torus_bench();
    CHECK(b.mesh.triangles.size() == 4608);
    CHECK(b.view.kx == 618 * 100 * 16);
    CHECK(torus_bench_pose(0).rx == 0);
    CHECK(torus_bench_pose(1).rx == 237);     // 1.3 degrees = 236.66 binary units
    CHECK(torus_bench_pose(1).ry == 127);     // 0.7 degrees = 127.43
    CHECK(torus_bench_pose(360).rx == 85197); // 468 degrees = 85196.8
}

TEST_CASE("torus bench coverage is an independent per-pixel edge test of its front faces") {
    // The pixels the bench draws are exactly those whose centres lie inside a
    // front-facing projected triangle by the reference edge test (the torus
    // is wholly in front of the camera, so nothing is clipped).
    const TorusBench b = make_torus_bench();
    auto fb = std::make_unique<Framebuffer>();
    for (int frame : {0, 100}) {
        CAPTURE(frame);
        render_torus_bench(b, frame, *fb);
        const ModelView mv = make_model_view(b.view, torus_bench_pose(frame));
        std::vector<RasterVertex> v;
        for (const Vec3& p : b.mesh.positions) {
            const ScreenPoint s = project(b.view, apply(mv, p));
            RasterVertex r;
            r.x = s.x;
            r.y = s.y;
            v.push_back(r);
        }
        std::vector<char> inside(static_cast<std::size_t>(kScreenW * kScreenH), 0);
        for (const Triangle& t : b.mesh.triangles) {
            const RasterVertex &p = v[t.a], &q = v[t.b], &r = v[t.c];
            if (signed_area2(p, q, r) <= 0) continue; // back-facing: culled
            const int x0 = std::max(0, std::min({p.x, q.x, r.x}) / 16 - 1);
            const int x1 = std::min(kScreenW - 1, std::max({p.x, q.x, r.x}) / 16 + 1);
            const int y0 = std::max(0, std::min({p.y, q.y, r.y}) / 16 - 1);
            const int y1 = std::min(kScreenH - 1, std::max({p.y, q.y, r.y}) / 16 + 1);
            for (int j = y0; j <= y1; ++j)
                for (int i = x0; i <= x1; ++i)
                    if (test::reference_covers(p, q, r, i, j))
                        inside[static_cast<std::size_t>(j * kScreenW + i)] = 1;
        }
        long mismatched = 0, covered = 0;
        for (std::size_t k = 0; k < inside.size(); ++k) {
            const bool drawn = fb->color[k] != b.background;
            covered += drawn;
            mismatched += drawn != (inside[k] != 0);
        }
        CHECK(covered > 10000); // a torus, not an empty frame
        CHECK(mismatched == 0);
    }
}
