// The demo's own meshes on top of the engine's builders: a trefoil knot tube,
// a lumpy ball with the topology of a subdivided cube (a morph target), and a
// sphere split into the two colours of a checkerboard. Integer arithmetic only.
#pragma once

#include "engine/mesh.hpp"

#include <array>
#include <cstdint>

namespace knot::fx {

// The (2,3) torus knot r = 2 + cos 3t, (r cos 2t, r sin 2t, -sin 3t) times
// `scale` (Q12), as a tube of radius `tube` (Q12): segments x sides quads.
Mesh make_trefoil(std::int32_t scale, std::int32_t tube, int segments, int sides);

// `ball` (a mesh whose vertices lie on a sphere of `radius` about the origin,
// e.g. spherify(make_cube(...))) with every vertex pushed out or in by a
// lumpy function of its direction, up to `amount` (Q12); same topology.
Mesh make_lumpy(const Mesh& ball, std::int32_t radius, std::int32_t amount);

// Vertex normals from the faces around each position (vertices at the same
// position share one normal, so seams of duplicated vertices disappear).
void smooth_normals(Mesh& mesh);

// The tunnel's centre line at depth z (Q12): x = 3 sin(2 pi z / 40),
// y = 2 sin(2 pi z / 56) world units, a gentle wiggle the camera path follows.
Vec3 tunnel_centre(std::int32_t z);

// A tube of radius `radius` (Q12) around tunnel_centre from z = 0 to
// `length` whole units, a ring every unit, `sides` around; faces and
// normals inward; u once around (periodic), v once every 4 units.
Mesh make_tunnel(std::int32_t radius, int length, int sides);

// make_sphere's triangles split by the parity of their (segment, ring) cell.
std::array<Mesh, 2> checker_split(const Mesh& sphere, int segments, int rings);

} // namespace knot::fx
