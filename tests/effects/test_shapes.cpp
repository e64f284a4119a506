// The demo's own meshes: sizes, closure, orientation and topology.
#include "effects/scene.hpp"
#include "effects/shapes.hpp"

#include <doctest/doctest.h>

#include <map>
#include <stdexcept>

using namespace knot;
using namespace knot::fx;

namespace {

std::int64_t length(Vec3 v) {
    return static_cast<std::int64_t>(isqrt64(static_cast<std::uint64_t>(dot64(v, v))));
}

// Every triangle's geometric normal agrees with its vertices' normals.
bool consistently_wound(const Mesh& m) {
    for (const Triangle& t : m.triangles) {
        const Vec3 g = normalize_q14(
            cross64(m.positions[t.b] - m.positions[t.a], m.positions[t.c] - m.positions[t.a]));
        if (dot64(g, m.normals[t.a] + m.normals[t.b] + m.normals[t.c]) <= 0) return false;
    }
    return true;
}

} // namespace

TEST_CASE("the trefoil is a closed tube of unit normals wound outward") {
    const Mesh m = make_trefoil(4096, 1024, 64, 6);
    CHECK(m.positions.size() == 384);
    CHECK(m.triangles.size() == 768);
    CHECK(m.face_normals.size() == 768);
    for (const Vec3& n : m.normals) {
        CHECK(length(n) >= kUnit - 2);
        CHECK(length(n) <= kUnit + 2);
    }
    CHECK(consistently_wound(m));
    // The first ring surrounds the curve's start (3, 0, 0): its vertices
    // average there and lie one tube radius away from it.
    std::int64_t sx = 0, sy = 0, sz = 0;
    for (int j = 0; j < 6; ++j) {
        const Vec3 p = m.positions[static_cast<std::size_t>(j)];
        sx += p.x, sy += p.y, sz += p.z;
        const std::int64_t r = length(p - Vec3{3 * 4096, 0, 0});
        CHECK(r >= 1022);
        CHECK(r <= 1026);
    }
    CHECK(sx / 6 == doctest::Approx(3 * 4096).epsilon(0.001));
    CHECK(sy / 6 == doctest::Approx(0).epsilon(0.001));
    CHECK(sz / 6 == doctest::Approx(0).epsilon(0.001));
    CHECK_THROWS_AS(make_trefoil(4096, 1024, 4, 6), std::invalid_argument);
}

TEST_CASE("smooth_normals gives vertices at one position one normal") {
    Mesh cube = make_cube(4096, 2);
    smooth_normals(cube);
    std::map<std::tuple<int, int, int>, Vec3> seen;
    bool shared = true;
    for (std::size_t i = 0; i < cube.positions.size(); ++i) {
        const Vec3 p = cube.positions[i];
        const auto key = std::make_tuple(p.x, p.y, p.z);
        const auto [it, fresh] = seen.emplace(key, cube.normals[i]);
        shared = shared && (fresh || it->second == cube.normals[i]);
    }
    CHECK(shared);
    CHECK(seen.size() == 26); // 3x3x3 grid points on the surface
    // The centre of a face is surrounded by flat faces.
    CHECK(seen.at({4096, 0, 0}) == Vec3{kUnit, 0, 0});
    CHECK(seen.at({0, -4096, 0}) == Vec3{0, -kUnit, 0});
}

TEST_CASE("make_lumpy keeps the topology and moves vertices radially within its amount") {
    const Mesh ball = spherify(make_cube(4096, 6), 8192);
    const Mesh lumpy = make_lumpy(ball, 8192, 2048);
    CHECK(lumpy.triangles == ball.triangles);
    CHECK(lumpy.positions.size() == ball.positions.size());
    std::int64_t lo = 1 << 30, hi = 0;
    for (const Vec3& p : lumpy.positions) {
        lo = std::min(lo, length(p));
        hi = std::max(hi, length(p));
    }
    CHECK(lo >= 8192 - 2048 - 2);
    CHECK(hi <= 8192 + 2048 + 2);
    CHECK(hi - lo > 2048); // really lumpy
    CHECK(consistently_wound(lumpy));
    CHECK_THROWS_AS(make_lumpy(ball, 8192, 8192), std::invalid_argument);
}

TEST_CASE("checker_split shares the sphere's triangles out by cell parity") {
    const Mesh sphere = make_sphere(4096, 8, 4, Faces::inside);
    const std::array<Mesh, 2> parts = checker_split(sphere, 8, 4);
    CHECK(parts[0].triangles.size() == 24);
    CHECK(parts[1].triangles.size() == 24);
    CHECK(parts[0].face_normals.size() == 24);
    CHECK(parts[0].positions == sphere.positions);
    // Column 0: the south cap and band 2 are even, bands 1 and 3 odd.
    CHECK(parts[0].triangles[0] == sphere.triangles[0]);
    CHECK(parts[1].triangles[0] == sphere.triangles[1]);
    CHECK(parts[1].triangles[1] == sphere.triangles[2]);
    CHECK(parts[0].triangles[1] == sphere.triangles[3]);
    CHECK_THROWS_AS(checker_split(sphere, 8, 5), std::invalid_argument);
}

TEST_CASE("Binder and Sampler: names resolved once, each track converted by its own q") {
    TrackSet set;
    for (int q : {8, 4, 13}) {
        // The same motion in real units: (1, -2, 0.5) -> (2, 0, 0.5) over 10 frames.
        Track pos;
        pos.name = "a.pos" + std::to_string(q);
        pos.dims = 3;
        pos.q = q;
        const std::int32_t one = 1 << q;
        Key k0, k1;
        k0.frame = 0;
        k0.value = {one, -2 * one, one / 2};
        k1.frame = 10;
        k1.value = {2 * one, 0, one / 2};
        pos.keys = {k0, k1};
        build_track(pos);
        set.tracks.push_back(pos);
    }
    const SceneEntry entry{
        "a",
        10,
        nullptr,
        {{"pos8", 3, Unit::world}, {"pos4", 3, Unit::world}, {"pos13", 3, Unit::factor}}};
    const UserTextures no_textures;
    const Binder bind(set, entry, no_textures);
    CHECK(bind("pos8").index == 0);
    CHECK(bind("pos8").q == 8);
    CHECK(bind("pos8").engine_q == 12);
    CHECK(bind("pos13").engine_q == 8);
    CHECK_THROWS_AS(bind("camera.zoom"), std::logic_error);
    const Sampler mid(set, 5, EvalMode::linear);
    // 1.5, -1, 0.5 in Q12, whatever the file's q.
    CHECK(mid.position(bind("pos8")) == Vec3{6144, -4096, 2048});
    CHECK(mid.position(bind("pos4")) == Vec3{6144, -4096, 2048});
    // Q13 to Q8: 1.5 * 256 = 384 (exact), -1 -> -256, 0.5 -> 128.
    CHECK(mid.position(bind("pos13")) == Vec3{384, -256, 128});
    CHECK(Sampler(set, 0, EvalMode::spline).position(bind("pos4")) == Vec3{4096, -8192, 2048});
}
