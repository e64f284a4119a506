// Texture mapping: procedural textures' exact texels, perspective-correct
// interpolation against a per-pixel double-precision reference, affine
// visibly not, shademap modulation, the environment map's centre, mesh uvs.
#include "raster_reference.hpp"

#include "engine/draw2d.hpp"
#include "engine/feedback.hpp"
#include "engine/png.hpp"
#include "engine/render.hpp"
#include "engine/texture.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace knot;
using namespace knot::test;

namespace {

// Each texel's colour is its own coordinates: red x, green y.
Texture id_texture() {
    Texture t = make_texture(8);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            t.texels[static_cast<std::size_t>(y * 256 + x)] = rgb(x, y, 7);
    return t;
}

// The distance between two texel indices around a 256-texel wrap.
int wrap_distance(int a, int b) {
    const int d = ((a - b) % 256 + 256) % 256;
    return d > 128 ? 256 - d : d;
}

struct QuadCorner {
    double x, y, z, u, v; // camera space (world units), texels
};

// The steep floor quad: 4 units wide, from 1.2 to 12 units deep, one unit
// below the eye; 4 repeats across and 16 along.
constexpr QuadCorner kQuad[4] = {
    {-2, -1, 1.2, 0, 0}, {2, -1, 1.2, 1024, 0}, {2, -1, 12, 1024, 4096}, {-2, -1, 12, 0, 4096}};

// Projected as the engine would (focal 256 pixels, centre (160, 100)),
// snapped to sub-pixels, depth 2^32 / (z in Q12), u and v in Q8 texels.
RasterVertex project_corner(const QuadCorner& c) {
    RasterVertex r;
    r.x = static_cast<std::int32_t>(std::lround((160 + 256 * c.x / c.z) * 16));
    r.y = static_cast<std::int32_t>(std::lround((100 - 256 * c.y / c.z) * 16));
    r.value[plane_depth] = static_cast<std::int32_t>(std::llround(4294967296.0 / (c.z * 4096)));
    r.value[plane_u] = static_cast<std::int32_t>(c.u * 256);
    r.value[plane_v] = static_cast<std::int32_t>(c.v * 256);
    return r;
}

// Exact u and v at a pixel centre inside triangle (a, b, c): barycentric
// weights of the snapped screen corners, u/z, v/z and 1/z interpolated
// linearly and divided, all in double. Texels are the floor.
void reference_uv(const RasterVertex* t, int i, int j, double& u, double& v) {
    const double px = 16.0 * i + 8, py = 16.0 * j + 8;
    auto area = [](double ax, double ay, double bx, double by, double cx, double cy) {
        return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    };
    const double total = area(t[0].x, t[0].y, t[1].x, t[1].y, t[2].x, t[2].y);
    const double l0 = area(px, py, t[1].x, t[1].y, t[2].x, t[2].y) / total;
    const double l1 = area(t[0].x, t[0].y, px, py, t[2].x, t[2].y) / total;
    const double l2 = 1 - l0 - l1;
    const double w0 = t[0].value[plane_depth], w1 = t[1].value[plane_depth],
                 w2 = t[2].value[plane_depth];
    const double w = l0 * w0 + l1 * w1 + l2 * w2;
    u = (l0 * w0 * t[0].value[plane_u] + l1 * w1 * t[1].value[plane_u] +
         l2 * w2 * t[2].value[plane_u]) /
        w / 256;
    v = (l0 * w0 * t[0].value[plane_v] + l1 * w1 * t[1].value[plane_v] +
         l2 * w2 * t[2].value[plane_v]) /
        w / 256;
}

struct QuadErrors {
    int max_error = 0; // texels, worst of u and v
    long pixels = 0;
};

std::unique_ptr<Framebuffer> black_frame() {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    return fb;
}

RasterStyle texture_style(RasterFill fill, const Texture& tex, bool perspective) {
    RasterStyle rs;
    rs.fill = fill;
    rs.texture = &tex;
    rs.perspective = perspective;
    rs.cull_back = false;
    return rs;
}

QuadErrors draw_quad(bool perspective) {
    const Texture tex = id_texture();
    auto fb = black_frame();
    const RasterStyle rs = texture_style(RasterFill::texture, tex, perspective);
    RasterVertex q[4];
    for (int k = 0; k < 4; ++k)
        q[k] = project_corner(kQuad[k]);
    const RasterVertex tris[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
    for (const auto& t : tris)
        raster_triangle(raster_target(*fb), rs, t[0], t[1], t[2]);
    QuadErrors e;
    for (int j = 0; j < kScreenH; ++j)
        for (int i = 0; i < kScreenW; ++i)
            for (const auto& t : tris) {
                if (!reference_covers(t[0], t[1], t[2], i, j)) continue;
                double u = 0, v = 0;
                reference_uv(t, i, j, u, v);
                const Pixel p = fb->color[static_cast<std::size_t>(j * kScreenW + i)];
                const int got_u = static_cast<int>((p >> 16) & 255),
                          got_v = static_cast<int>((p >> 8) & 255);
                const int eu = wrap_distance(got_u, static_cast<int>(std::floor(u)) & 255);
                const int ev = wrap_distance(got_v, static_cast<int>(std::floor(v)) & 255);
                e.max_error = std::max({e.max_error, eu, ev});
                ++e.pixels;
            }
    return e;
}

} // namespace

TEST_CASE("procedural textures: exact texels") {
    const Texture x = make_xor_texture(8, rgb(0, 0, 0), rgb(255, 255, 255));
    CHECK(x.at(3, 5) == rgb(6, 6, 6)); // 3 ^ 5 = 6: mix weight 6, (255 * 6 + 128) >> 8 = 6
    CHECK(x.at(255, 0) == rgb(255, 255, 255));
    CHECK(x.at(256 + 3, -256 + 5) == rgb(6, 6, 6)); // wraps both ways
    const Texture c = make_checker_texture(6, 3, rgb(1, 2, 3), rgb(4, 5, 6));
    CHECK(c.size() == 64);
    CHECK(c.at(0, 0) == rgb(1, 2, 3));
    CHECK(c.at(8, 0) == rgb(4, 5, 6));
    CHECK(c.at(8, 8) == rgb(1, 2, 3));
    CHECK(c.at(7, 15) == rgb(4, 5, 6));
    // The plasma repeats seamlessly: every term has whole periods across.
    const Texture p = make_plasma_texture(8);
    CHECK(p.texels.size() == 65536);
    const Texture env = make_chrome_texture(8);
    CHECK(env.at(128, 40) != env.at(128, 216)); // sky above, ground below
    CHECK_THROWS_AS(make_texture(11), std::invalid_argument);
    CHECK_THROWS_AS(make_texture(-1), std::invalid_argument);
}

TEST_CASE("perspective-correct texturing matches the double-precision reference within one texel") {
    const QuadErrors e = draw_quad(true);
    CHECK(e.pixels > 15000);
    // Nearest sampling of the exact coordinates, off by at most one texel
    // where the exact value lies within a rounding step of a texel edge
    // (the linear steps between divisions every 16 pixels are part of that).
    CHECK(e.max_error <= 1);
}

TEST_CASE("affine texturing visibly differs from the reference on the same quad") {
    const QuadErrors e = draw_quad(false);
    CHECK(e.pixels > 15000);
    CHECK(e.max_error > 32);
}

TEST_CASE("shademap: the texel modulated by the interpolated shade") {
    const Texture tex = make_checker_texture(8, 8, rgb(200, 100, 50), rgb(200, 100, 50));
    auto fb = black_frame();
    RasterStyle rs = texture_style(RasterFill::shademap, tex, false);
    rs.depth_test = false;
    // Shade 128 everywhere: level 128 (+ 128 >> 7 = 129): c * 129 >> 8.
    const RasterVertex a{8, 8, {100, 128, 0, 0, 0}}, b{1608, 8, {100, 128, 0, 0, 0}},
        c{8, 1608, {100, 128, 0, 0, 0}};
    CHECK(raster_triangle(raster_target(*fb), rs, a, b, c));
    CHECK(fb->color[10 * kScreenW + 10] == rgb(100, 50, 25)); // 200 * 129 >> 8 = 100, 50, 25
    // Shade 255 is the texel itself.
    const RasterVertex d{8, 8, {100, 255, 0, 0, 0}}, e{1608, 8, {100, 255, 0, 0, 0}},
        f{8, 1608, {100, 255, 0, 0, 0}};
    CHECK(raster_triangle(raster_target(*fb), rs, d, e, f));
    CHECK(fb->color[10 * kScreenW + 10] == rgb(200, 100, 50));
}

TEST_CASE("an environment-mapped sphere facing the camera samples the map's centre at its centre") {
    const Texture tex = id_texture();
    // A pole toward the camera, whose normal there is (0, 0, -1) in view space.
    const Mesh ball = make_sphere(kPosOne, 32, 16);
    Camera cam;
    cam.position = {0, 0, -4 * kPosOne};
    const View view = make_view(cam);
    ObjectTransform o;
    o.rx = kAngleTurn / 4; // the sphere's y axis (its poles) turned onto the view axis
    Style st;
    st.shading = Shading::flat;
    st.texture = TextureMap{&tex, Mapping::environment, true, 1, 1};
    auto fb = black_frame();
    draw_mesh(*fb, view, ball, o, Light{}, st);
    const Pixel centre = fb->color[100 * kScreenW + 160];
    CHECK(((centre >> 16) & 255) >= 127);
    CHECK(((centre >> 16) & 255) <= 128);
    CHECK(((centre >> 8) & 255) >= 127);
    CHECK(((centre >> 8) & 255) <= 128);
    // Towards the rim the map's edge: far right of the disc samples u near 255.
    int rightmost = 0;
    for (int x = 160; x < kScreenW; ++x)
        if (fb->color[100 * kScreenW + x] != 0) rightmost = x;
    const Pixel rim = fb->color[static_cast<std::size_t>(100 * kScreenW + rightmost)];
    CHECK(((rim >> 16) & 255) > 230);
}

TEST_CASE("mesh builders give texture coordinates; morph keeps them") {
    const Mesh t = make_torus(kPosOne, kPosOne / 2, 8, 4);
    REQUIRE(t.uvs.size() == t.positions.size());
    CHECK(t.uv_periodic);
    CHECK(t.uvs[0] == TexCoord{0, 0});
    CHECK(t.uvs[1 * 4 + 2] == TexCoord{kUvOne / 8, kUvOne / 2}); // segment 1 of 8, ring 2 of 4
    const Mesh s = make_sphere(kPosOne, 4, 4);
    REQUIRE(s.uvs.size() == s.positions.size());
    CHECK(s.uvs.front() == TexCoord{kUvOne / 8, 0});         // the south pole of segment 0 of 4
    CHECK(s.uvs.back() == TexCoord{7 * kUvOne / 8, kUvOne}); // the north pole of segment 3
    CHECK(s.uvs[4 + 4 + 3] == TexCoord{3 * kUvOne / 4, 2 * kUvOne / 4}); // ring 2, segment 3
    const Mesh c = make_cube(kPosOne, 2);
    REQUIRE(c.uvs.size() == c.positions.size());
    CHECK_FALSE(c.uv_periodic);
    CHECK(c.uvs[4] == TexCoord{kUvOne / 2, kUvOne / 2}); // face 0's centre vertex
    Mesh m;
    morph(c, spherify(c, kPosOne), 2048, m);
    CHECK(m.uvs == c.uvs);
}

TEST_CASE("feedback: one step of the recurrence, and how far back a trail must start") {
    auto trail = black_frame();
    auto fresh = black_frame();
    trail->color[5] = rgb(200, 100, 0);
    fresh->color[5] = rgb(0, 100, 200);
    fresh->color[kScreenW * 100] = rgb(255, 255, 255); // row 100: beyond the rows blended
    blend_feedback(*trail, *fresh, 100, 192);
    // 0.25 of the fresh frame and 0.75 of the trail, rounded: (200 * 192 + 128) >> 8 = 150.
    CHECK(trail->color[5] == rgb(150, 100, 50));
    CHECK(trail->color[kScreenW * 100] == 0);
    CHECK(trail->color[6] == 0);
    // 255 * 0.75^k falls under half a level (128) at k = 3: 255, 191, 143, 107.
    CHECK(feedback_depth(192, 8) == 3);
    CHECK(feedback_depth(0, 8) == 1);
    CHECK(feedback_depth(256, 8) == 8);
    CHECK(feedback_depth(192, 2) == 2);
}

namespace {

std::string be32(std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
}

// A PNG chunk: length, type, data and the CRC zlib computes.
std::string png_chunk(const std::string& type, const std::string& data) {
    const std::string body = type + data;
    const auto crc =
        crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
    return be32(static_cast<std::uint32_t>(data.size())) + body +
           be32(static_cast<std::uint32_t>(crc));
}

// A PNG file of the given header size (8-bit RGB, or `colour` type at `depth`
// bits with `before_idat` chunks, such as a PLTE) whose one IDAT chunk is
// `raw` deflated: raw need not match the size, to make hostile files.
std::string rgb_png(std::uint32_t w, std::uint32_t h, const std::string& raw, char depth = 8,
                    char colour = 2, const std::string& before_idat = "") {
    const auto chunk = png_chunk;
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string z(size, '\0');
    REQUIRE(compress2(reinterpret_cast<Bytef*>(z.data()), &size,
                      reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                      9) == Z_OK);
    z.resize(size);
    const std::string ihdr = be32(w) + be32(h) + std::string{depth, colour, 0, 0, 0};
    return "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) + before_idat + chunk("IDAT", z) +
           chunk("IEND", "");
}

// The error decoding `bytes` as t.png gives, or "no error".
std::string error_of(const std::string& bytes) {
    try {
        decode_texture_png(bytes, "t.png");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("a hostile texture PNG is refused without decoding its claims") {
    // The reference: a 1 x 1 texel, a filter byte and three colour bytes.
    CHECK(decode_texture_png(rgb_png(1, 1, std::string("\0\x10\x20\x30", 4)), "t.png").texels ==
          std::vector<Pixel>{rgb(0x10, 0x20, 0x30)});
    // A 16384 x 16384 header with one row of data: refused by its size, not
    // after allocating the 768 MiB its pixels would take.
    CHECK(error_of(rgb_png(16384, 16384, std::string(3 * 16384 + 1, '\0'))) ==
          "t.png: a texture must be square with a power-of-two side of 1 to 1024 texels, not "
          "16384x16384");
    // A 1 x 1 texel followed by 40 MiB of zeros (a 40 KB file): the inflater
    // stops at a bound instead of taking the memory the stream asks for.
    CHECK(error_of(rgb_png(1, 1, std::string(std::size_t{40} << 20, '\0'))) ==
          "t.png: not a readable PNG (more image data than its size holds)");
    // An IDAT whose length runs past the file's end (4 GiB): stb_image
    // refuses it without a reason of its own.
    const std::string whole = rgb_png(64, 64, std::string(64 * 193, '\0'));
    const std::string head = whole.substr(0, 33);
    const std::string iend = whole.substr(whole.size() - 12);
    REQUIRE(head.substr(12, 4) == "IHDR");
    REQUIRE(iend.substr(4, 4) == "IEND");
    CHECK(error_of(head + "\xff\xff\xff\xf0IDAT" + std::string(100, '\0') + iend) ==
          "t.png: not a readable PNG (corrupt data)");
    // Cut short inside its header or its image data, or before IEND: said so.
    const std::size_t idat = whole.find("IDAT");
    REQUIRE(idat == 37);
    for (const std::size_t cut : {std::size_t{20}, idat + 8, whole.size() - 12}) {
        CAPTURE(cut);
        CHECK(error_of(whole.substr(0, cut)) == "t.png: not a readable PNG (cut short: no IEND "
                                                "chunk)");
    }
    // IHDR's own size, however large: refused by its numbers.
    CHECK(error_of(rgb_png(0x7fffffff, 0x7fffffff, "")) ==
          "t.png: a texture must be square with a power-of-two side of 1 to 1024 texels, not "
          "2147483647x2147483647");
    CHECK(error_of(rgb_png(0, 0, "")) == "t.png: a texture must be square with a power-of-two "
                                         "side of 1 to 1024 texels, not 0x0");
}

TEST_CASE("a palette PNG indexing past its PLTE, or a chunk failing its CRC, is refused; a short "
          "palette its pixels stay inside decodes exactly") {
    // 2 x 2 texels, 8-bit palette indices: rows of a filter byte (0) and two indices.
    const std::string two = png_chunk("PLTE", std::string("\x10\x20\x30\xa0\xb0\xc0", 6));
    const auto indices = [](char a, char b, char c, char d) {
        return std::string{0, a, b, 0, c, d};
    };
    // Two entries of the 256 an 8-bit index reaches, every pixel inside them.
    CHECK(decode_texture_png(rgb_png(2, 2, indices(0, 1, 1, 0), 8, 3, two), "t.png").texels ==
          std::vector<Pixel>{rgb(0x10, 0x20, 0x30), rgb(0xa0, 0xb0, 0xc0), rgb(0xa0, 0xb0, 0xc0),
                             rgb(0x10, 0x20, 0x30)});
    // Index 2, 17 or 255 has no entry: stb_image would read its palette's
    // uninitialised rest (a frame that changed from run to run).
    for (const char past : {'\x02', '\x11', '\xff'}) {
        CAPTURE(static_cast<int>(static_cast<unsigned char>(past)));
        CHECK(error_of(rgb_png(2, 2, indices(0, 1, past, 0), 8, 3, two)) ==
              "t.png: not a readable PNG (a pixel indexes past its 2-entry palette)");
    }
    // A tRNS longer than the PLTE (5 alphas for 2 entries) is refused as
    // stb_image refuses it in a full palette.
    CHECK(error_of(rgb_png(2, 2, indices(0, 1, 1, 0), 8, 3,
                           two + png_chunk("tRNS", std::string(5, '\x80')))) ==
          "t.png: not a readable PNG (bad tRNS len)");
    // A tRNS within the PLTE: the colours as without it (knot keeps no alpha).
    CHECK(decode_texture_png(rgb_png(2, 2, indices(0, 1, 1, 0), 8, 3,
                                     two + png_chunk("tRNS", std::string(2, '\x80'))),
                             "t.png")
              .texels == std::vector<Pixel>{rgb(0x10, 0x20, 0x30), rgb(0xa0, 0xb0, 0xc0),
                                            rgb(0xa0, 0xb0, 0xc0), rgb(0x10, 0x20, 0x30)});
    // 2-bit indices (4 reachable), 3 entries: index 3 is past them. One
    // byte a row: pixels (0, 3) are 0b00'11 << 4.
    const std::string three = png_chunk("PLTE", std::string(9, '\x40'));
    CHECK(error_of(rgb_png(2, 2, std::string{0, 0x30, 0, 0x10}, 2, 3, three)) ==
          "t.png: not a readable PNG (a pixel indexes past its 3-entry palette)");
    CHECK(decode_texture_png(rgb_png(2, 2, std::string{0, 0x20, 0, 0x10}, 2, 3, three), "t.png")
              .texels == std::vector<Pixel>(4, rgb(0x40, 0x40, 0x40)));
    // A CRC that does not match its chunk: the byte-flipped file is damaged,
    // whichever chunk it is in.
    const std::string good = rgb_png(1, 1, std::string("\0\x10\x20\x30", 4));
    REQUIRE(good.substr(12, 4) == "IHDR");
    std::string bad_ihdr = good;
    bad_ihdr[29] = static_cast<char>(bad_ihdr[29] ^ 1); // IHDR's CRC
    CHECK(error_of(bad_ihdr) ==
          "t.png: not a readable PNG (its IHDR chunk fails its CRC check: a damaged file)");
    std::string bad_idat = good;
    const std::size_t idat = good.find("IDAT");
    bad_idat[idat + 6] = static_cast<char>(bad_idat[idat + 6] ^ 0x40); // inside the data
    CHECK(error_of(bad_idat) ==
          "t.png: not a readable PNG (its IDAT chunk fails its CRC check: a damaged file)");
}

TEST_CASE("a user PNG texture from its bytes: exact texels, or one clear error naming it") {
    const std::string dir = fresh_dir("texture_png");
    // A 4 x 4 image with distinct texels, written by the engine's own PNG writer.
    std::vector<Pixel> px(16);
    for (int i = 0; i < 16; ++i)
        px[static_cast<std::size_t>(i)] = rgb(16 * i, 255 - 16 * i, i);
    write_png(dir + "/four.png", px.data(), 4, 4, 4);
    const Texture t = decode_texture_png(read_file(dir + "/four.png"), "four.png");
    CHECK(t.size() == 4);
    CHECK(t.texels == px);
    CHECK(t.at(1, 2) == rgb(16 * 9, 255 - 16 * 9, 9));

    write_png(dir + "/wide.png", px.data(), 4, 2, 4);
    CHECK(error_of(read_file(dir + "/wide.png")) ==
          "t.png: a texture must be square with a power-of-two side of 1 to 1024 texels, not 4x2");
    write_png(dir + "/three.png", px.data(), 3, 3, 4);
    CHECK(error_of(read_file(dir + "/three.png")) ==
          "t.png: a texture must be square with a power-of-two side of 1 to 1024 texels, not 3x3");
    CHECK(error_of("not a png at all").rfind("t.png: not a readable PNG (", 0) == 0);
    CHECK(error_of("") == "t.png: the texture file is empty");
    CHECK(error_of(std::string(kMaxTexturePngBytes + 1, 'x')) ==
          "t.png: the texture file is larger than 64 MiB");
}
