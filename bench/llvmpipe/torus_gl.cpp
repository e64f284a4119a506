// The bench torus through OpenGL ES 3: mesh and texture upload, one small
// shader pair per look, and the per-frame draw.
#include "bench/llvmpipe/torus_gl.hpp"

#include "engine/raster.hpp"

#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace knot::llvmpipe {

namespace {

// Camera space as knot has it (x right, y up, z away from the viewer) to
// clip space: x and y by the focal lengths of the 320x200 screen, depth
// between knot's near plane and a far plane well behind the torus.
constexpr float kNear = 1.0f / 16, kFar = 64.0f;

const char* const kVertexShader = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
uniform mat3 linear;    // object -> camera, rotation and scale
uniform vec3 offset;
uniform vec4 project;   // x and y focal lengths, depth scale and offset
uniform vec3 to_light;  // object space, unit
out vec3 shade;
out vec2 coord;
void main() {
    vec3 c = linear * position + offset;
    gl_Position = vec4(c.x * project.x, c.y * project.y, c.z * project.z + project.w, c.z);
#if LOOK == 0
    shade = COLOR * clamp(AMBIENT + DIFFUSE * max(dot(normal, to_light), 0.0), 0.0, 1.0);
#elif LOOK == 1
    coord = uv;
#else
    vec3 n = linear * normal; // knot's sphere map: the centre faces the viewer
    coord = vec2(0.5 + n.x * REACH, 0.5 - n.y * REACH);
#endif
}
)";

const char* const kFragmentShader = R"(
precision highp float;
in vec3 shade;
in vec2 coord;
uniform sampler2D map;
out vec4 color;
void main() {
#if LOOK == 0
    color = vec4(shade, 1.0);
#else
    color = texture(map, coord);
#endif
}
)";

GLuint compile(GLenum kind, const std::string& source) {
    const GLuint s = glCreateShader(kind);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("llvmpipe bench: shader: ") + log);
    }
    return s;
}

std::string fl(double v) {
    return std::to_string(v);
}

std::string prelude(const TorusBench& b, TorusLook look) {
    const auto ch = [&](int shift) { return fl(((b.style.color >> shift) & 255) / 255.0); };
    const int size = b.style.texture ? b.style.texture->texture->size() : 1;
    return "#version 300 es\n#define LOOK " + std::to_string(static_cast<int>(look)) +
           "\n#define COLOR vec3(" + ch(16) + ", " + ch(8) + ", " + ch(0) + ")\n#define AMBIENT " +
           fl(b.light.ambient / 255.0) + "\n#define DIFFUSE " + fl(b.light.diffuse / 255.0) +
           // knot's environment_uv reaches half a texel short of the rim.
           "\n#define REACH " + fl(0.5 - 0.5 / size) + "\n";
}

GLuint link_program(const TorusBench& b, TorusLook look) {
    const std::string head = prelude(b, look);
    const GLuint vs = compile(GL_VERTEX_SHADER, head + kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, head + kFragmentShader);
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("llvmpipe bench: the shaders do not link");
    return p;
}

struct GlVertex {
    float position[3], normal[3], uv[2];
};

// knot's mesh as GL vertices. A periodic mesh's triangle across the seam
// gets copies of its corners shifted by whole repeats, so that every corner
// is within half a repeat of the first, as the rasterizer's shortest way round.
void build_buffers(const TorusBench& b, std::vector<GlVertex>& vertices,
                   std::vector<GLuint>& indices) {
    const Mesh& m = b.mesh;
    const bool uv_mapped = b.style.texture && b.style.texture->mapping == Mapping::uv;
    const double ru = uv_mapped ? b.style.texture->repeat_u : 1,
                 rv = uv_mapped ? b.style.texture->repeat_v : 1;
    std::map<std::tuple<std::uint32_t, long, long>, GLuint> made;
    const auto vertex = [&](std::uint32_t i, long su, long sv) {
        const auto key = std::make_tuple(i, su, sv);
        if (const auto it = made.find(key); it != made.end()) return it->second;
        GlVertex v{};
        const Vec3 p = m.positions[i], n = m.normals[i];
        const float pos[3] = {float(p.x) / kPosOne, float(p.y) / kPosOne, float(p.z) / kPosOne};
        const float nor[3] = {float(n.x) / kUnit, float(n.y) / kUnit, float(n.z) / kUnit};
        for (int k = 0; k < 3; ++k) {
            v.position[k] = pos[k];
            v.normal[k] = nor[k];
        }
        const TexCoord uv = i < m.uvs.size() ? m.uvs[i] : TexCoord{};
        v.uv[0] = float((double(uv.u) / kUvOne + double(su)) * ru);
        v.uv[1] = float((double(uv.v) / kUvOne + double(sv)) * rv);
        vertices.push_back(v);
        return made[key] = static_cast<GLuint>(vertices.size() - 1);
    };
    // Whole periods to add to `c` to bring it within half a period of `first`.
    const auto shift = [&](std::int32_t first, std::int32_t c) {
        if (!m.uv_periodic) return 0L;
        const double d = double(c - first) / kUvOne;
        return static_cast<long>(-std::floor(d + 0.5));
    };
    for (const Triangle& t : m.triangles) {
        const std::uint32_t c[3] = {t.a, t.b, t.c};
        for (std::uint32_t i : c) {
            const long su = shift(m.uvs[t.a].u, m.uvs[i].u), sv = shift(m.uvs[t.a].v, m.uvs[i].v);
            indices.push_back(vertex(i, su, sv));
        }
    }
}

GLuint upload_texture(const Texture& tex) {
    std::vector<std::uint8_t> rgba;
    rgba.reserve(tex.texels.size() * 4);
    for (Pixel p : tex.texels)
        for (int s : {16, 8, 0, 24})
            rgba.push_back(s == 24 ? 255 : static_cast<std::uint8_t>(p >> s));
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, tex.size(), tex.size(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rgba.data());
    // Nearest, wrapped, no mipmaps: what knot samples.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return id;
}

} // namespace

GlTorus upload_torus(const TorusBench& b, TorusLook look) {
    GlTorus t;
    t.look = look;
    t.program = link_program(b, look);
    t.u_linear = glGetUniformLocation(t.program, "linear");
    t.u_offset = glGetUniformLocation(t.program, "offset");
    t.u_project = glGetUniformLocation(t.program, "project");
    t.u_to_light = glGetUniformLocation(t.program, "to_light");
    std::vector<GlVertex> vertices;
    std::vector<GLuint> indices;
    build_buffers(b, vertices, indices);
    t.index_count = static_cast<GLsizei>(indices.size());
    glGenVertexArrays(1, &t.vertex_array);
    glBindVertexArray(t.vertex_array);
    glGenBuffers(1, &t.vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, t.vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GlVertex)),
                 vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &t.index_buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, t.index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)),
                 indices.data(), GL_STATIC_DRAW);
    const auto attrib = [](GLuint loc, int n, std::size_t offset) {
        glEnableVertexAttribArray(loc);
        glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, sizeof(GlVertex),
                              reinterpret_cast<const void*>(offset));
    };
    attrib(0, 3, offsetof(GlVertex, position));
    attrib(1, 3, offsetof(GlVertex, normal));
    attrib(2, 2, offsetof(GlVertex, uv));
    glBindVertexArray(0);
    if (b.style.texture) t.texture = upload_texture(*b.style.texture->texture);
    return t;
}

void release_torus(GlTorus& t) {
    glDeleteTextures(1, &t.texture);
    glDeleteBuffers(1, &t.index_buffer);
    glDeleteBuffers(1, &t.vertex_buffer);
    glDeleteVertexArrays(1, &t.vertex_array);
    glDeleteProgram(t.program);
    t = {};
}

void draw_torus(const GlTorus& t, const TorusBench& b, int frame) {
    const ObjectTransform pose = torus_bench_pose(frame);
    const ModelView mv = make_model_view(b.view, pose);
    float linear[9];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            linear[j * 3 + i] = float(mv.linear.m[i][j]) / kUnit; // column-major
    const float offset[3] = {float(mv.offset.x) / kPosOne, float(mv.offset.y) / kPosOne,
                             float(mv.offset.z) / kPosOne};
    // knot: pixel x = 160 + X / Z * kx / (256 * 16), y = 100 - Y / Z * ky / (256 * 16).
    const float fx = float(b.view.kx) / (256.0f * kSubpixel) / (kScreenW / 2.0f);
    const float fy = float(b.view.ky) / (256.0f * kSubpixel) / (kScreenH / 2.0f);
    const float project[4] = {fx, fy, (kFar + kNear) / (kFar - kNear),
                              -2 * kFar * kNear / (kFar - kNear)};
    const Vec3 to_light = transpose(object_rotation(pose)) * b.light.direction;
    const float light[3] = {float(to_light.x) / kUnit, float(to_light.y) / kUnit,
                            float(to_light.z) / kUnit};

    glClearColor(float((b.background >> 16) & 255) / 255, float((b.background >> 8) & 255) / 255,
                 float(b.background & 255) / 255, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    // knot's winding (cross(b - a, c - a) out of the surface, in a camera
    // space with z away from the viewer) is clockwise on screen.
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
    glUseProgram(t.program);
    glUniformMatrix3fv(t.u_linear, 1, GL_FALSE, linear);
    glUniform3fv(t.u_offset, 1, offset);
    glUniform4fv(t.u_project, 1, project);
    if (t.u_to_light >= 0) glUniform3fv(t.u_to_light, 1, light);
    if (t.texture) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, t.texture);
    }
    glBindVertexArray(t.vertex_array);
    glDrawElements(GL_TRIANGLES, t.index_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glFinish();
}

std::vector<Pixel> read_frame(const Offscreen& o) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(o.width) * o.height * 4);
    glReadPixels(0, 0, o.width, o.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    std::vector<Pixel> out(static_cast<std::size_t>(o.width) * o.height);
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const std::uint8_t* p =
                &rgba[(static_cast<std::size_t>(o.height - 1 - y) * o.width + x) * 4];
            out[static_cast<std::size_t>(y) * o.width + x] = rgb(p[0], p[1], p[2]);
        }
    return out;
}

} // namespace knot::llvmpipe
