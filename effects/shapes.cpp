// Builders of the demo's own shapes (see shapes.hpp).
#include "effects/shapes.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace knot::fx {

namespace {

Vec3 scale_q14(Vec3 v, std::int32_t s) {
    return {mul_q14(v.x, s), mul_q14(v.y, s), mul_q14(v.z, s)};
}

// The trefoil's centre line at step i of n, Q12.
Vec3 trefoil_point(std::int64_t i, int n, std::int32_t scale) {
    const Angle t = step_angle(i, n);
    const std::int32_t r = 2 * kUnit + cos_q14(3 * t); // Q14
    const Vec3 q{mul_q14(r, cos_q14(2 * t)), mul_q14(r, sin_q14(2 * t)), -sin_q14(3 * t)};
    return scale_q14(q, scale); // Q14 * Q12 >> 14 = Q12
}

// Two triangles per quad of a tube of `rings` rings of `sides` vertices
// each (ring i at i * sides), joining ring i to ring i + 1 modulo `rings`
// for i < bands: bands == rings closes the tube into a loop.
void add_tube_triangles(Mesh& m, int bands, int rings, int sides) {
    auto at = [&](int i, int j) {
        return static_cast<std::uint32_t>((i % rings) * sides + (j % sides));
    };
    for (int i = 0; i < bands; ++i)
        for (int j = 0; j < sides; ++j) {
            add_triangle(m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
            add_triangle(m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
}

} // namespace

Mesh make_trefoil(std::int32_t scale, std::int32_t tube, int segments, int sides) {
    if (scale <= 0 || tube <= 0 || segments < 8 || sides < 3 || segments * sides >= (1 << 20))
        throw std::invalid_argument("make_trefoil: positive sizes, at least 8 segments, 3 sides");
    Mesh m;
    for (int i = 0; i < segments; ++i) {
        const Vec3 prev = trefoil_point(i - 1 + segments, segments, scale);
        const Vec3 here = trefoil_point(i, segments, scale);
        const Vec3 next = trefoil_point(i + 1, segments, scale);
        // Frenet frame from central differences: tangent, then the binormal
        // from the tangent and the curvature, then the normal from those two.
        const Vec3 tangent = normalize_q14(next - prev);
        const Vec3 bend = (next - here) - (here - prev);
        const Vec3 binormal = normalize_q14(cross64(tangent, bend));
        const Vec3 normal = normalize_q14(cross64(binormal, tangent));
        for (int j = 0; j < sides; ++j) {
            const Angle a = step_angle(j, sides);
            const Vec3 dir =
                normalize_q14(scale_q14(normal, cos_q14(a)) + scale_q14(binormal, sin_q14(a)));
            m.positions.push_back(here + scale_q14(dir, tube));
            m.normals.push_back(dir);
            // Once along the knot and once around the tube, rounded to nearest.
            m.uvs.push_back(
                {static_cast<std::int32_t>((std::int64_t{i} * kUvOne + segments / 2) / segments),
                 static_cast<std::int32_t>((std::int64_t{j} * kUvOne + sides / 2) / sides)});
        }
    }
    m.uv_periodic = true;
    add_tube_triangles(m, segments, segments, sides);
    compute_face_normals(m);
    return m;
}

void smooth_normals(Mesh& m) {
    const std::size_t n = m.positions.size();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    auto less = [&](std::uint32_t a, std::uint32_t b) {
        const Vec3 p = m.positions[a], q = m.positions[b];
        if (p.x != q.x) return p.x < q.x;
        if (p.y != q.y) return p.y < q.y;
        if (p.z != q.z) return p.z < q.z;
        return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    // group[v]: the first vertex (in sorted order) at v's position.
    std::vector<std::uint32_t> group(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t v = order[k];
        group[v] = (k > 0 && m.positions[order[k - 1]] == m.positions[v]) ? group[order[k - 1]] : v;
    }
    std::vector<Vec3l> sum(n);
    for (const Triangle& t : m.triangles) {
        const Vec3l c =
            cross64(m.positions[t.b] - m.positions[t.a], m.positions[t.c] - m.positions[t.a]);
        for (std::uint32_t v : {t.a, t.b, t.c}) {
            Vec3l& s = sum[group[v]];
            s.x += c.x;
            s.y += c.y;
            s.z += c.z;
        }
    }
    for (std::size_t v = 0; v < n; ++v) {
        const Vec3 nv = normalize_q14(sum[group[v]]);
        if (!(nv == Vec3{})) m.normals[v] = nv;
    }
}

Mesh make_lumpy(const Mesh& ball, std::int32_t radius, std::int32_t amount) {
    if (radius <= 0 || amount < 0 || amount >= radius)
        throw std::invalid_argument("make_lumpy: 0 <= amount < radius");
    Mesh m = ball;
    for (Vec3& p : m.positions) {
        const Vec3 d = normalize_q14(p);
        // Three waves of the direction: six big lumps along the axes with
        // smaller ones between (Q14 product in -1..1).
        const std::int64_t sx = sin_q14(d.x * 6 + kAngleTurn / 4);
        const std::int64_t sy = sin_q14(d.y * 6 + kAngleTurn / 4);
        const std::int64_t sz = sin_q14(d.z * 6 + kAngleTurn / 4);
        const auto lump = static_cast<std::int32_t>(round_shift(sx * sy * sz, 2 * kUnitShift));
        const std::int32_t r = radius + mul_q14(amount, lump);
        p = scale_q14(d, r);
    }
    smooth_normals(m);
    compute_face_normals(m);
    return m;
}

Vec3 tunnel_centre(std::int32_t z) {
    const auto x = static_cast<Angle>(floor_div(std::int64_t{z} * kAngleTurn, 40 * kPosOne));
    const auto y = static_cast<Angle>(floor_div(std::int64_t{z} * kAngleTurn, 56 * kPosOne));
    return {mul_q14(3 * kPosOne, sin_q14(x)), mul_q14(2 * kPosOne, sin_q14(y)), z};
}

Mesh make_tunnel(std::int32_t radius, int length, int sides) {
    if (radius <= 0 || length < 1 || length > 4096 || sides < 3 || sides > 256)
        throw std::invalid_argument("make_tunnel: positive radius, 1..4096 units, 3..256 sides");
    Mesh m;
    for (int i = 0; i <= length; ++i) {
        const Vec3 c = tunnel_centre(i * kPosOne);
        for (int j = 0; j < sides; ++j) {
            const Angle a = step_angle(j, sides);
            const Vec3 out{cos_q14(a), sin_q14(a), 0};
            m.positions.push_back(c + scale_q14(out, radius));
            m.normals.push_back(-out);
            m.uvs.push_back(
                {static_cast<std::int32_t>((std::int64_t{j} * kUvOne + sides / 2) / sides),
                 i * kUvOne / 4});
        }
    }
    m.uv_periodic = true;
    add_tube_triangles(m, length, length + 1, sides);
    compute_face_normals(m);
    return m;
}

std::array<Mesh, 2> checker_split(const Mesh& sphere, int segments, int rings) {
    const std::size_t per_column = static_cast<std::size_t>(2 * (rings - 1));
    if (segments < 2 || rings < 2 ||
        sphere.triangles.size() != per_column * static_cast<std::size_t>(segments))
        throw std::invalid_argument("checker_split: not a make_sphere(segments, rings) mesh");
    std::array<Mesh, 2> out;
    for (Mesh& o : out) {
        o.positions = sphere.positions;
        o.normals = sphere.normals;
        o.uvs = sphere.uvs;
        o.uv_periodic = sphere.uv_periodic;
    }
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
        const std::size_t column = t / per_column, k = t % per_column;
        // Per column: the south cap, two triangles per ring band, the north cap.
        const std::size_t band = k == 0                ? 0
                                 : k + 1 == per_column ? static_cast<std::size_t>(rings - 1)
                                                       : (k - 1) / 2 + 1;
        Mesh& o = out[(column + band) & 1u];
        o.triangles.push_back(sphere.triangles[t]);
        o.face_normals.push_back(sphere.face_normals[t]);
    }
    return out;
}

} // namespace knot::fx
