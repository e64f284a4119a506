// draw_mesh: the per-frame pipeline. Vertices are transformed, lit and
// projected once each; triangles wholly inside the guard band go straight to
// the rasterizer, the rest are clipped in camera space first.
#include "engine/render.hpp"

#include "engine/clip.hpp"
#include "engine/raster.hpp"

#include <algorithm>
#include <vector>

namespace knot {

namespace {

struct PainterTriangle {
    std::int64_t key = 0; // summed depth: smaller is farther, drawn first
    RasterVertex v[3];
    Pixel color = 0;
};

// Per-thread buffers reused from frame to frame, so drawing allocates nothing
// once warm and parallel renders need no locks.
struct Scratch {
    std::vector<Vec3> camera;
    std::vector<RasterVertex> screen;
    std::vector<std::uint8_t> codes;
    std::vector<PainterTriangle> painter;
};
thread_local Scratch scratch;

// A clipped corner's fog weight comes from its own depth, exactly as a
// vertex's does, rather than being interpolated along the cut edge.
RasterVertex to_raster(const View& view, const ClipVertex& c, const std::optional<Fog>& fog) {
    const ScreenPoint s = project(view, c.p);
    RasterVertex r{s.x, s.y, {}};
    r.value[plane_depth] = s.depth;
    r.value[plane_shade] = c.value[clip_shade];
    r.value[plane_fog] = fog ? fog_weight(*fog, c.p.z) : 0;
    r.value[plane_u] = c.value[clip_u];
    r.value[plane_v] = c.value[clip_v];
    return r;
}

ClipVertex to_clip(const Scratch& s, std::uint32_t i) {
    ClipVertex c{s.camera[i], {}};
    c.value[clip_shade] = s.screen[i].value[plane_shade];
    c.value[clip_u] = s.screen[i].value[plane_u];
    c.value[clip_v] = s.screen[i].value[plane_v];
    return c;
}

std::int32_t clamp32(std::int64_t v) {
    return static_cast<std::int32_t>(std::clamp<std::int64_t>(v, INT32_MIN, INT32_MAX));
}

// Every vertex's texture coordinates in Q8 texels.
void texture_vertices(const View& view, const Mesh& mesh, const ObjectTransform& object,
                      const TextureMap& map, Scratch& s) {
    const int size = map.texture->size();
    const std::size_t n = s.screen.size();
    if (map.mapping == Mapping::environment) {
        const Mat3 to_view = view.rotation * rotation_xyz(object.rx, object.ry, object.rz);
        for (std::size_t i = 0; i < n; ++i) {
            const EnvCoord e = environment_uv(to_view * mesh.normals[i], size);
            s.screen[i].value[plane_u] = e.u;
            s.screen[i].value[plane_v] = e.v;
        }
        return;
    }
    const bool has_uvs = mesh.uvs.size() >= n;
    for (std::size_t i = 0; i < n; ++i) {
        const TexCoord uv = has_uvs ? mesh.uvs[i] : TexCoord{};
        // Q16 repeats times texels a side is Q16 texels; Q8 is 8 bits fewer.
        s.screen[i].value[plane_u] = clamp32((std::int64_t{uv.u} * map.repeat_u * size) >> 8);
        s.screen[i].value[plane_v] = clamp32((std::int64_t{uv.v} * map.repeat_v * size) >> 8);
    }
}

// The raster fill for a style: textured styles are shademaps when lit, and
// when faded (a constant level, set per vertex by prepare_vertices).
RasterFill raster_fill(const Style& style) {
    const bool gouraud = style.shading == Shading::gouraud;
    if (!style.texture) return gouraud ? RasterFill::gouraud : RasterFill::flat;
    return gouraud || style.fade < kFactorOne ? RasterFill::shademap : RasterFill::texture;
}

// Every vertex once: camera-space position, outcode, and its raster vertex
// (projected only when inside every clip plane; clipped corners are projected later).
void prepare_vertices(const View& view, const Mesh& mesh, const ObjectTransform& object,
                      Vec3 to_light, const Light& light, const Style& style, Scratch& s) {
    const ModelView mv = make_model_view(view, object);
    const bool gouraud = style.shading == Shading::gouraud;
    // A shademap's level is the light times the fade (the ramp does both for
    // plain Gouraud); an unlit faded texture is the fade alone.
    const std::int32_t fade = std::clamp(style.fade, 0, kFactorOne);
    const bool textured = style.texture.has_value();
    const std::size_t n = std::min(mesh.positions.size(), mesh.normals.size());
    s.camera.resize(n);
    s.screen.resize(n);
    s.codes.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 c = apply(mv, mesh.positions[i]);
        s.camera[i] = c;
        const std::uint8_t code = outcode(view, c);
        s.codes[i] = code;
        RasterVertex& r = s.screen[i];
        if (code == 0) {
            const ScreenPoint p = project(view, c);
            r.x = p.x;
            r.y = p.y;
            r.value[plane_depth] = p.depth;
        }
        std::int32_t shade =
            gouraud ? light_intensity(mesh.normals[i], to_light, light.ambient, light.diffuse)
                    : 255;
        if (textured) shade = (shade * fade + QFactor::half) >> kFactorShift;
        r.value[plane_shade] = gouraud || textured ? shade : 0;
        r.value[plane_fog] = 0;
    }
    if (textured) texture_vertices(view, mesh, object, *style.texture, s);
    if (style.fog)
        for (std::size_t i = 0; i < n; ++i)
            s.screen[i].value[plane_fog] = fog_weight(*style.fog, s.camera[i].z);
}

RasterStyle raster_style(const Style& style, const ColorRamp& ramp, bool mesh_periodic) {
    RasterStyle rs;
    rs.fill = raster_fill(style);
    if (style.texture) {
        rs.texture = style.texture->texture;
        rs.perspective = style.texture->perspective;
        // Environment coordinates never wrap; mesh coordinates may, at a seam.
        rs.uv_periodic = style.texture->mapping == Mapping::uv && mesh_periodic;
    }
    rs.depth_test = style.visibility != Visibility::painter;
    rs.cull_back = style.cull_back;
    rs.ramp = ramp.data();
    if (style.fog) {
        rs.fog = true;
        rs.fog_color = fade_color(style.fog->color, style.fade);
    }
    return rs;
}

// Where finished screen triangles go: straight to the rasterizer, or, in
// painter's mode, into the list that is sorted and drawn at the end.
struct Sink {
    RasterTarget target;
    RasterStyle rs;
    bool painter;
    std::vector<PainterTriangle>& queue;

    void emit(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c, Pixel color) {
        if (painter) {
            const std::int64_t area = signed_area2(a, b, c);
            if (area == 0 || (area < 0 && rs.cull_back)) return;
            queue.push_back(
                {std::int64_t{a.value[plane_depth]} + b.value[plane_depth] + c.value[plane_depth],
                 {a, b, c},
                 color});
        } else {
            rs.flat_color = color;
            raster_triangle(target, rs, a, b, c);
        }
    }

    void flush() {
        if (!painter) return;
        std::stable_sort(
            queue.begin(), queue.end(),
            [](const PainterTriangle& a, const PainterTriangle& b) { return a.key < b.key; });
        for (const PainterTriangle& p : queue) {
            rs.flat_color = p.color;
            raster_triangle(target, rs, p.v[0], p.v[1], p.v[2]);
        }
    }
};

// A triangle crossing a clip plane: cut in camera space, then drawn as a fan.
void draw_clipped(const View& view, const Scratch& s, Triangle tri, std::uint8_t planes,
                  const std::optional<Fog>& fog, Pixel color, Sink& sink) {
    const ClipPolygon poly =
        clip_triangle(view, to_clip(s, tri.a), to_clip(s, tri.b), to_clip(s, tri.c), planes);
    if (poly.count < 3) return;
    const RasterVertex first = to_raster(view, poly.v[0], fog);
    RasterVertex prev = to_raster(view, poly.v[1], fog);
    for (int k = 2; k < poly.count; ++k) {
        const RasterVertex next = to_raster(view, poly.v[static_cast<std::size_t>(k)], fog);
        sink.emit(first, prev, next, color);
        prev = next;
    }
}

} // namespace

void draw_mesh(Framebuffer& fb, const View& view, const Mesh& mesh, const ObjectTransform& object,
               const Light& light, const Style& style) {
    // Lighting happens in object space: one matrix product per frame instead
    // of one per normal.
    const Vec3 to_light = transpose(object_rotation(object)) * light.direction;
    Scratch& s = scratch;
    prepare_vertices(view, mesh, object, to_light, light, style, s);
    const std::size_t n = s.screen.size();
    const ColorRamp ramp = make_ramp(style.color, style.fade);
    // Flat colour per face only for untextured flat shading.
    const bool face_colour = style.shading == Shading::flat && !style.texture;

    RasterTarget target = raster_target(fb, view.viewport.height);
    target.width = std::clamp(view.viewport.width, 0, kScreenW);
    s.painter.clear();
    Sink sink{target, raster_style(style, ramp, mesh.uv_periodic),
              style.visibility == Visibility::painter, s.painter};

    const bool face_normals = mesh.face_normals.size() == mesh.triangles.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle tri = mesh.triangles[t];
        if (tri.a >= n || tri.b >= n || tri.c >= n) continue;
        Pixel color = 0;
        if (face_colour) {
            const Vec3 fn = face_normals ? mesh.face_normals[t] : mesh.normals[tri.a];
            color = ramp[static_cast<std::size_t>(
                light_intensity(fn, to_light, light.ambient, light.diffuse))];
        }
        const std::uint8_t ca = s.codes[tri.a], cb = s.codes[tri.b], cc = s.codes[tri.c];
        if ((ca | cb | cc) == 0) {
            const RasterVertex& va = s.screen[tri.a];
            const RasterVertex& vb = s.screen[tri.b];
            const RasterVertex& vc = s.screen[tri.c];
            // Culling here spares half of a closed mesh the call.
            if (style.cull_back && signed_area2(va, vb, vc) <= 0) continue;
            sink.emit(va, vb, vc, color);
        } else if ((ca & cb & cc) == 0) { // not wholly outside one plane
            draw_clipped(view, s, tri, static_cast<std::uint8_t>(ca | cb | cc), style.fog, color,
                         sink);
        }
    }
    sink.flush();
}

} // namespace knot
