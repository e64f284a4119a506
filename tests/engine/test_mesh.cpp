// Mesh builders: counts, outward winding, unit normals, morphs, letters.
#include "engine/letters.hpp"
#include "engine/mesh.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

using namespace knot;

namespace {

// Triangles whose geometric normal disagrees with their vertex normals.
int misoriented(const Mesh& m) {
    int bad = 0;
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        const Triangle t = m.triangles[i];
        const Vec3 n = m.normals[t.a] + m.normals[t.b] + m.normals[t.c];
        bad += dot64(m.face_normals[i], n) <= 0;
    }
    return bad;
}

// Normals further than 2 LSB from unit length.
int not_unit(const Mesh& m) {
    int bad = 0;
    for (Vec3 n : m.normals) {
        const auto len =
            static_cast<std::int64_t>(isqrt64(static_cast<std::uint64_t>(dot64(n, n))));
        bad += std::llabs(len - kUnit) > 2;
    }
    return bad;
}

} // namespace

TEST_CASE("torus: counts, exact points, outward winding") {
    const Mesh t = make_torus(kPosOne, 1638, 96, 24);
    CHECK(t.positions.size() == 2304);
    CHECK(t.triangles.size() == 4608);
    CHECK(t.face_normals.size() == 4608);
    CHECK(t.positions[0] == Vec3{4096 + 1638, 0, 0});
    CHECK(t.normals[0] == Vec3{kUnit, 0, 0});
    CHECK(t.positions[6] == Vec3{4096, 0, 1638});           // a quarter around the tube
    CHECK(t.positions[24 * 24] == Vec3{0, 4096 + 1638, 0}); // a quarter around the torus
    CHECK(misoriented(t) == 0);
    CHECK(not_unit(t) == 0);
}

TEST_CASE("cube: a grid per face, sharp normals") {
    const Mesh c = make_cube(kPosOne, 2);
    CHECK(c.positions.size() == 6 * 9);
    CHECK(c.triangles.size() == 6 * 8);
    CHECK(misoriented(c) == 0);
    CHECK(c.normals[0] == Vec3{-kUnit, 0, 0});
    CHECK(c.positions[0] == Vec3{-kPosOne, -kPosOne, -kPosOne});
    CHECK(c.positions[4] == Vec3{-kPosOne, 0, 0}); // the middle of the -x face
}

TEST_CASE("sphere: poles, rings, inside and outside faces") {
    const Mesh s = make_sphere(2 * kPosOne, 16, 8);
    CHECK(s.positions.size() == 16 + 7 * 16 + 16); // a pole vertex per segment at each end
    CHECK(s.triangles.size() == 16 * 2 + 16 * 6 * 2);
    for (int i = 0; i < 16; ++i) {
        CHECK(s.positions[static_cast<std::size_t>(i)] == Vec3{0, -2 * kPosOne, 0});
        CHECK(s.positions[s.positions.size() - 1 - static_cast<std::size_t>(i)] ==
              Vec3{0, 2 * kPosOne, 0});
    }
    CHECK(misoriented(s) == 0);
    CHECK(not_unit(s) == 0);
    const Mesh in = make_sphere(2 * kPosOne, 16, 8, Faces::inside);
    CHECK(in.positions == s.positions);
    CHECK(misoriented(in) == 0);
    int outward = 0;
    for (std::size_t i = 0; i < in.positions.size(); ++i)
        outward += dot64(in.normals[i], in.positions[i]) >= 0;
    CHECK(outward == 0);
    CHECK(in.triangles[0] == Triangle{s.triangles[0].a, s.triangles[0].c, s.triangles[0].b});
}

TEST_CASE("sphere uvs: no triangle spans more than one segment in u, the poles' u mid-segment") {
    for (const int segments : {3, 8, 24, 40}) {
        CAPTURE(segments);
        const Mesh s = make_sphere(kPosOne, segments, 6);
        REQUIRE(s.uvs.size() == s.positions.size());
        const double one_segment = 1.0 / segments;
        int caps = 0;
        for (const Triangle& t : s.triangles) {
            // u in repeats, each corner brought to within half a turn of the
            // first (the mesh is periodic in u), in double precision.
            const double u0 = s.uvs[t.a].u / 65536.0;
            double lo = u0, hi = u0;
            double us[3];
            int k = 0;
            for (std::uint32_t i : {t.a, t.b, t.c}) {
                double u = s.uvs[i].u / 65536.0;
                u -= std::floor(u - u0 + 0.5);
                us[k++] = u;
                lo = std::min(lo, u);
                hi = std::max(hi, u);
            }
            CHECK(hi - lo <= one_segment + 1.0 / 65536);
            // A cap triangle: one corner at a pole (v 0 or 1), halfway in u
            // between the other two.
            for (int p = 0; p < 3; ++p) {
                const std::uint32_t idx = p == 0 ? t.a : p == 1 ? t.b : t.c;
                if (s.uvs[idx].v != 0 && s.uvs[idx].v != 65536) continue;
                ++caps;
                const double mid = (us[(p + 1) % 3] + us[(p + 2) % 3]) / 2;
                CHECK(std::abs(us[p] - mid) <= 1.0 / 65536);
            }
        }
        CHECK(caps == 2 * segments);
    }
}

TEST_CASE("morph blends positions exactly and keeps normals unit") {
    const Mesh cube = make_cube(kPosOne, 4);
    const Mesh ball = spherify(cube, kPosOne);
    CHECK(ball.positions[0] == Vec3{-2365, -2365, -2365}); // 4096 / sqrt(3) = 2364.8
    CHECK(misoriented(ball) == 0);
    Mesh out;
    morph(cube, ball, 0, out);
    CHECK(out.positions == cube.positions);
    morph(cube, ball, kMorphOne, out);
    CHECK(out.positions == ball.positions);
    morph(cube, ball, kMorphOne / 2, out);
    CHECK(out.positions[0] == Vec3{-3231, -3231, -3231}); // (-4096 - 2365) / 2 = -3230.5, floored
    CHECK(not_unit(out) == 0);
    CHECK(misoriented(out) == 0);
    CHECK_THROWS_AS(morph(cube, make_cube(kPosOne, 3), 100, out), std::invalid_argument);
}

TEST_CASE("extruded letters: faces only toward empty cells") {
    // 'I' has 11 set pixels; 24 of their side faces are exposed.
    const Mesh i = make_text_mesh("I", 256, 512);
    CHECK(i.triangles.size() == 2 * (2 * 11 + 24));
    CHECK(i.positions.size() == 4 * (2 * 11 + 24));
    CHECK(misoriented(i) == 0);
    // Centred on the set pixels: columns 2..4 and rows 0..6 of the cell.
    std::int32_t x_min = 0, x_max = 0, y_max = 0, z_min = 0;
    for (Vec3 p : i.positions) {
        x_min = std::min(x_min, p.x);
        x_max = std::max(x_max, p.x);
        y_max = std::max(y_max, p.y);
        z_min = std::min(z_min, p.z);
    }
    CHECK(x_min == -384);
    CHECK(x_max == 384);
    CHECK(y_max == 896);
    CHECK(z_min == -256);
    CHECK(make_text_mesh(" ", 256, 256).triangles.empty());
    CHECK(make_text_mesh("KNOT", 256, 256).triangles.size() >
          make_text_mesh("I", 256, 256).triangles.size());
}

TEST_CASE("add_triangle winds a triangle to agree with its vertex normals") {
    Mesh m;
    // A triangle in the z = 0 plane; cross(b - a, c - a) of (0,0),(1,0),(0,1) is +z.
    m.positions = {{0, 0, 0}, {kPosOne, 0, 0}, {0, kPosOne, 0}};
    m.normals = {{0, 0, kUnit}, {0, 0, kUnit}, {0, 0, kUnit}};
    add_triangle(m, 0, 1, 2); // agrees: kept
    m.normals = {{0, 0, -kUnit}, {0, 0, -kUnit}, {0, 0, -kUnit}};
    add_triangle(m, 0, 1, 2); // disagrees: b and c swapped
    REQUIRE(m.triangles.size() == 2);
    CHECK(m.triangles[0] == Triangle{0, 1, 2});
    CHECK(m.triangles[1] == Triangle{0, 2, 1});
}

TEST_CASE("mul_q14 and step_angle round to nearest") {
    CHECK(mul_q14(kUnit / 2, 3) == 2);    // 1.5 rounds up
    CHECK(mul_q14(kUnit / 2, -3) == -1);  // -1.5 rounds up too
    CHECK(mul_q14(11585, 11585) == 8192); // (16384 / sqrt 2)^2 = 8191.9 -> 8192
    CHECK(step_angle(1, 6) == 10923);     // 65536 / 6 = 10922.67
    CHECK(step_angle(5, 6) == 54613);     // 54613.33
    CHECK(step_angle(-1, 4) == -16384);
}
