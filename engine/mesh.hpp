// Triangle meshes in fixed point and their builders: cube, torus, sphere
// (outside or inside faces), a sphere-projected copy of a mesh, and the
// morph between two meshes of one topology. Every builder works from the
// integer sine table, so meshes are identical on every compiler.
#pragma once

#include "engine/fixed_math.hpp"

#include <cstdint>
#include <vector>

namespace knot {

struct Triangle {
    std::uint32_t a = 0, b = 0, c = 0;
    friend constexpr bool operator==(const Triangle&, const Triangle&) = default;
};

// Texture coordinates in Q16 repeats of the texture: 65536 is once across it.
inline constexpr std::int32_t kUvOne = QUv::one;
struct TexCoord {
    std::int32_t u = 0, v = 0;
    friend constexpr bool operator==(const TexCoord&, const TexCoord&) = default;
};

// Positions Q12; normals Q14 unit vectors; uvs one per position (or none).
// Triangles wind so that cross(b - a, c - a) points out of the surface
// (toward the viewer of a front face); face_normals holds that direction
// normalised. uv_periodic: the coordinates wrap at a seam (the last column
// of a torus meets u = 0 again), so a triangle takes the shortest way round.
struct Mesh {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;
    std::vector<Triangle> triangles;
    std::vector<Vec3> face_normals;
    std::vector<TexCoord> uvs;
    bool uv_periodic = false;
};

enum class Faces : std::uint8_t { outside, inside };

// A cube of half edge `half` (Q12) centred on the origin, each face a grid
// of n x n quads with the face's own vertices (sharp edges), each face
// textured once (0..1 in u and v).
Mesh make_cube(std::int32_t half, int n = 1);

// Torus about the z axis: `segments` around the major circle, `rings`
// around the tube. Radii Q12. segments * rings vertices, twice as many
// triangles. u runs once around the major circle, v once around the tube
// (periodic in both).
Mesh make_torus(std::int32_t major, std::int32_t minor, int segments, int rings);

// UV sphere with y as its axis: `segments` around, `rings` from pole to pole.
// Faces::inside turns faces and normals inward, for flying inside it. u runs
// once around (periodic), v from 0 at the south pole to 1 at the north. Each
// pole is one vertex per segment (the first and the last `segments`
// vertices), at u in the middle of its segment, so no triangle's u spans
// more than one segment.
Mesh make_sphere(std::int32_t radius, int segments, int rings, Faces faces = Faces::outside);

// The same topology with every vertex pushed onto a sphere of `radius`
// about the origin: a morph target for `mesh` (a subdivided cube becomes a ball).
Mesh spherify(const Mesh& mesh, std::int32_t radius);

// out = a + (b - a) * weight / kMorphOne (Q12), normals renormalised; texture
// coordinates are a's. Throws std::invalid_argument unless a and b have the
// same topology.
inline constexpr std::int32_t kMorphOne = QMorph::one;
void morph(const Mesh& a, const Mesh& b, std::int32_t weight_q12, Mesh& out);

// Appends triangle (a, b, c), swapping b and c if needed so that its
// geometric normal cross(b - a, c - a) agrees with its vertex normals: the
// builders need not reason about handedness case by case.
void add_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c);

// Appends a flat quad (corners in order around it) with its own four
// vertices, wound to face along `normal` (Q14), textured once across
// (p0 at uv (0, 0), p1 at (1, 0), p2 at (1, 1)). face_normals is not updated.
void append_quad(Mesh& mesh, Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3, Vec3 normal);

// Recomputes face_normals from positions and triangles.
void compute_face_normals(Mesh& mesh);

} // namespace knot
