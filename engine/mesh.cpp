// Mesh builders from the integer sine table, and the fixed-point morph.
#include "engine/mesh.hpp"

#include <stdexcept>

namespace knot {

namespace {

// i / n of one repeat, rounded to nearest.
std::int32_t uv_step(int i, int n) {
    return static_cast<std::int32_t>(floor_div(std::int64_t{i} * kUvOne + n / 2, n));
}

std::uint32_t add_vertex(Mesh& m, Vec3 p, Vec3 n, TexCoord uv) {
    m.positions.push_back(p);
    m.normals.push_back(n);
    m.uvs.push_back(uv);
    return static_cast<std::uint32_t>(m.positions.size() - 1);
}

void add_quad(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    add_triangle(m, a, b, c);
    add_triangle(m, a, c, d);
}

void require(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
}

} // namespace

void add_triangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    // The geometric normal is brought down to a Q14 direction first so that
    // the dot product with the summed vertex normals fits 64 bits.
    const Vec3 g =
        normalize_q14(cross64(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]));
    if (dot64(g, m.normals[a] + m.normals[b] + m.normals[c]) < 0) std::swap(b, c);
    m.triangles.push_back({a, b, c});
}

void append_quad(Mesh& m, Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3, Vec3 normal) {
    const std::uint32_t a = add_vertex(m, p0, normal, {0, 0}),
                        b = add_vertex(m, p1, normal, {kUvOne, 0});
    const std::uint32_t c = add_vertex(m, p2, normal, {kUvOne, kUvOne});
    const std::uint32_t d = add_vertex(m, p3, normal, {0, kUvOne});
    add_quad(m, a, b, c, d);
}

void compute_face_normals(Mesh& m) {
    m.face_normals.resize(m.triangles.size());
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        const Triangle& t = m.triangles[i];
        m.face_normals[i] = normalize_q14(
            cross64(m.positions[t.b] - m.positions[t.a], m.positions[t.c] - m.positions[t.a]));
    }
}

Mesh make_cube(std::int32_t half, int n) {
    require(half > 0 && n >= 1 && n <= 256, "make_cube: half > 0 and 1 <= n <= 256");
    Mesh m;
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign = -1; sign <= 1; sign += 2) {
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            for (int a = 0; a <= n; ++a) {
                for (int b = 0; b <= n; ++b) {
                    const auto u =
                        static_cast<std::int32_t>(-half + floor_div(std::int64_t{2} * half * a, n));
                    const auto v =
                        static_cast<std::int32_t>(-half + floor_div(std::int64_t{2} * half * b, n));
                    std::int32_t c[3];
                    std::int32_t nc[3] = {0, 0, 0};
                    c[axis] = sign * half;
                    c[(axis + 1) % 3] = u;
                    c[(axis + 2) % 3] = v;
                    nc[axis] = sign * kUnit;
                    add_vertex(m, {c[0], c[1], c[2]}, {nc[0], nc[1], nc[2]},
                               {uv_step(a, n), uv_step(b, n)});
                }
            }
            auto at = [&](int a, int b) {
                return base + static_cast<std::uint32_t>(a * (n + 1) + b);
            };
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b)
                    add_quad(m, at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1));
        }
    }
    compute_face_normals(m);
    return m;
}

Mesh make_torus(std::int32_t major, std::int32_t minor, int segments, int rings) {
    require(major > 0 && minor > 0 && segments >= 3 && rings >= 3 && segments * rings < (1 << 24),
            "make_torus: positive radii, at least 3 segments and 3 rings");
    Mesh m;
    for (int i = 0; i < segments; ++i) {
        const Angle u = step_angle(i, segments);
        const std::int32_t cu = cos_q14(u), su = sin_q14(u);
        for (int j = 0; j < rings; ++j) {
            const Angle v = step_angle(j, rings);
            const std::int32_t cv = cos_q14(v), sv = sin_q14(v);
            const std::int32_t ring = major + mul_q14(minor, cv);
            const Vec3 p{mul_q14(ring, cu), mul_q14(ring, su), mul_q14(minor, sv)};
            const Vec3 n = normalize_q14(Vec3{mul_q14(cv, cu), mul_q14(cv, su), sv});
            add_vertex(m, p, n, {uv_step(i, segments), uv_step(j, rings)});
        }
    }
    m.uv_periodic = true;
    auto at = [&](int i, int j) {
        return static_cast<std::uint32_t>((i % segments) * rings + (j % rings));
    };
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < rings; ++j)
            add_quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    compute_face_normals(m);
    return m;
}

Mesh make_sphere(std::int32_t radius, int segments, int rings, Faces faces) {
    require(radius > 0 && segments >= 3 && rings >= 2 && segments * rings < (1 << 24),
            "make_sphere: positive radius, at least 3 segments and 2 rings");
    const std::int32_t flip = faces == Faces::inside ? -1 : 1;
    Mesh m;
    auto add_point = [&](Angle lat, Angle lon, TexCoord uv) {
        const std::int32_t cl = cos_q14(lat), sl = sin_q14(lat);
        const std::int32_t co = cos_q14(lon), so = sin_q14(lon);
        const Vec3 d = normalize_q14(Vec3{mul_q14(cl, co), sl, mul_q14(cl, so)});
        const Vec3 p{mul_q14(radius, d.x), mul_q14(radius, d.y), mul_q14(radius, d.z)};
        return add_vertex(m, p, {flip * d.x, flip * d.y, flip * d.z}, uv);
    };
    // Each pole is `segments` vertices at one point, one per cap triangle,
    // with u in the middle of its segment: a single pole vertex would have
    // one u for triangles all the way round, and their texture would swirl.
    const auto pole = [&](Angle lat, std::int32_t v) {
        const std::uint32_t first = static_cast<std::uint32_t>(m.positions.size());
        for (int i = 0; i < segments; ++i)
            add_point(lat, 0, {uv_step(2 * i + 1, 2 * segments), v});
        return first;
    };
    const std::uint32_t south = pole(-kAngleTurn / 4, 0);
    for (int j = 1; j < rings; ++j) {
        const Angle lat = -kAngleTurn / 4 + step_angle(j, 2 * rings);
        for (int i = 0; i < segments; ++i)
            add_point(lat, step_angle(i, segments), {uv_step(i, segments), uv_step(j, rings)});
    }
    const std::uint32_t north = pole(kAngleTurn / 4, kUvOne);
    m.uv_periodic = true;
    auto at = [&](int j, int i) { // ring j in 1..rings-1
        return static_cast<std::uint32_t>(segments + (j - 1) * segments + (i % segments));
    };
    for (int i = 0; i < segments; ++i) {
        const auto cap = static_cast<std::uint32_t>(i);
        add_triangle(m, south + cap, at(1, i), at(1, i + 1));
        for (int j = 1; j + 1 < rings; ++j)
            add_quad(m, at(j, i), at(j, i + 1), at(j + 1, i + 1), at(j + 1, i));
        add_triangle(m, north + cap, at(rings - 1, i + 1), at(rings - 1, i));
    }
    compute_face_normals(m);
    return m;
}

Mesh spherify(const Mesh& mesh, std::int32_t radius) {
    require(radius > 0, "spherify: positive radius");
    Mesh m = mesh;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const Vec3 d = normalize_q14(m.positions[i]);
        if (d == Vec3{}) continue;
        m.positions[i] = {mul_q14(radius, d.x), mul_q14(radius, d.y), mul_q14(radius, d.z)};
        // Inward-facing meshes stay inward-facing.
        m.normals[i] = dot64(mesh.normals[i], d) < 0 ? -d : d;
    }
    compute_face_normals(m);
    return m;
}

void morph(const Mesh& a, const Mesh& b, std::int32_t w, Mesh& out) {
    require(a.positions.size() == b.positions.size() && a.normals.size() == a.positions.size() &&
                b.normals.size() == b.positions.size() && a.triangles == b.triangles,
            "morph: meshes of different topology");
    auto lerp = [w](std::int32_t p, std::int32_t q) {
        return static_cast<std::int32_t>(p + ((std::int64_t{q - p} * w) >> 12));
    };
    const std::size_t n = a.positions.size();
    out.positions.resize(n);
    out.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 p = a.positions[i], q = b.positions[i];
        out.positions[i] = {lerp(p.x, q.x), lerp(p.y, q.y), lerp(p.z, q.z)};
        const Vec3 na = a.normals[i], nb = b.normals[i];
        const Vec3 nm = normalize_q14(Vec3{lerp(na.x, nb.x), lerp(na.y, nb.y), lerp(na.z, nb.z)});
        out.normals[i] = nm == Vec3{} ? na : nm;
    }
    if (&out != &a) {
        out.triangles = a.triangles;
        out.uvs = a.uvs;
        out.uv_periodic = a.uv_periodic;
    }
    compute_face_normals(out);
}

} // namespace knot
