// The fast zlib-stream encoder for PNG rows (engine/deflate.hpp). Two passes:
// the rows become tokens (literal bytes and whole-pixel matches), then each
// block of tokens gets Huffman codes fitted to its own counts and is written
// out. Integer code throughout; the output is a pure function of the input.
#include "engine/deflate.hpp"

#include <zlib.h> // adler32 only: the stream's checksum

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace knot {

namespace {

using u8 = std::uint8_t;
using u32 = std::uint32_t;
using u64 = std::uint64_t;

// ---- The deflate alphabet (RFC 1951, 3.2.5) --------------------------------

constexpr int kLitLenSymbols = 286; // 0..255 literals, 256 end of block, 257..285 lengths
constexpr int kDistSymbols = 30;
constexpr int kEndOfBlock = 256;
constexpr int kMinMatch = 3;
constexpr int kMaxMatch = 258;
constexpr int kWindow = 32768;
constexpr int kMaxCodeBits = 15;   // literal/length and distance codes
constexpr int kMaxCodeLenBits = 7; // the code-length code

struct SymbolBits {
    u32 symbol;   // length symbol (257..285) or distance symbol (0..29)
    int extra;    // extra bits after the symbol's code
    u32 extra_of; // their value
};

// Match length 3..258: 257 + x for x = len - 3 < 8, then four symbols for
// each power of two of x, with that many fewer two extra bits; 258 is 285.
constexpr SymbolBits length_symbol(int len) {
    const u32 x = static_cast<u32>(len - kMinMatch);
    if (len == kMaxMatch) return {285, 0, 0};
    if (x < 8) return {257 + x, 0, 0};
    const int nb = std::bit_width(x) - 1; // 3..7
    const int extra = nb - 2;
    const u32 top = (x >> extra) & 3u;
    return {257 + 4 * static_cast<u32>(nb - 1) + top, extra, x - ((4 + top) << extra)};
}

// Distance 1..32768: x = dist - 1; symbols 0..3 are x itself, then two for
// each power of two of x, with one extra bit fewer than that power.
constexpr SymbolBits distance_symbol(int dist) {
    const u32 x = static_cast<u32>(dist - 1);
    if (x < 4) return {x, 0, 0};
    const int nb = std::bit_width(x) - 1; // 2..14
    const int extra = nb - 1;
    const u32 top = (x >> extra) & 1u;
    return {2 * static_cast<u32>(nb) + top, extra, x - ((2 + top) << extra)};
}

// Spot checks against RFC 1951's tables.
static_assert(length_symbol(10).symbol == 264 && length_symbol(11).symbol == 265);
static_assert(length_symbol(12).extra_of == 1 && length_symbol(227).symbol == 284);
static_assert(length_symbol(257).extra_of == 30 && length_symbol(258).symbol == 285);
static_assert(distance_symbol(5).symbol == 4 && distance_symbol(7).symbol == 5);
static_assert(distance_symbol(24577).symbol == 29 && distance_symbol(32768).extra_of == 8191);

// ---- Huffman codes ---------------------------------------------------------

struct Code {
    std::array<u32, kLitLenSymbols> bits{}; // bit-reversed: deflate writes codes MSB first
    std::array<u8, kLitLenSymbols> length{};
};

// Optimal code lengths for `freq`, none longer than `limit`: Huffman's
// lengths by the two-queue method on the sorted counts, then, when some are
// too long, the code is deepened elsewhere until it is complete again (each
// step moves one leaf from depth d to d + 1 and puts a too-long one beside
// it). Fewer than two used symbols get a two-symbol code: every decoder
// accepts a complete code.
void code_lengths(const u32* freq, int n, int limit, u8* length) {
    struct Leaf {
        u32 freq;
        int symbol;
    };
    std::array<Leaf, kLitLenSymbols> leaf{};
    int m = 0;
    for (int s = 0; s < n; ++s)
        if (freq[s] != 0) leaf[static_cast<std::size_t>(m++)] = {freq[s], s};
    std::fill(length, length + n, u8{0});
    if (m < 2) {
        const int used = m == 1 ? leaf[0].symbol : 0;
        length[used] = 1;
        length[used == 0 ? 1 : 0] = 1;
        return;
    }
    std::sort(leaf.begin(), leaf.begin() + m, [](const Leaf& a, const Leaf& b) {
        return a.freq != b.freq ? a.freq < b.freq : a.symbol < b.symbol;
    });
    // Nodes 0..m-1 are the leaves, m.. the joins, each made after its children.
    std::array<u64, 2 * kLitLenSymbols> weight{};
    std::array<int, 2 * kLitLenSymbols> parent{};
    for (int i = 0; i < m; ++i)
        weight[static_cast<std::size_t>(i)] = leaf[static_cast<std::size_t>(i)].freq;
    int next_leaf = 0, next_join = m;
    auto smallest = [&](int made) {
        const bool take_leaf =
            next_leaf < m && (next_join >= made || weight[static_cast<std::size_t>(next_leaf)] <=
                                                       weight[static_cast<std::size_t>(next_join)]);
        return take_leaf ? next_leaf++ : next_join++;
    };
    for (int made = m; made < 2 * m - 1; ++made) {
        const int a = smallest(made), b = smallest(made);
        weight[static_cast<std::size_t>(made)] =
            weight[static_cast<std::size_t>(a)] + weight[static_cast<std::size_t>(b)];
        parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(b)] = made;
    }
    std::array<int, 2 * kLitLenSymbols> depth{};
    for (int i = 2 * m - 3; i >= 0; --i)
        depth[static_cast<std::size_t>(i)] =
            depth[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])] + 1;

    std::array<int, kMaxCodeBits + 1> count{};
    for (int i = 0; i < m; ++i)
        ++count[static_cast<std::size_t>(std::min(depth[static_cast<std::size_t>(i)], limit))];
    u64 kraft = 0; // in units of 2^-limit; a complete code sums to 2^limit
    for (int d = 1; d <= limit; ++d)
        kraft += static_cast<u64>(count[static_cast<std::size_t>(d)]) << (limit - d);
    while (kraft > (u64{1} << limit)) {
        --count[static_cast<std::size_t>(limit)];
        for (int d = limit - 1; d > 0; --d) {
            if (count[static_cast<std::size_t>(d)] != 0) {
                --count[static_cast<std::size_t>(d)];
                count[static_cast<std::size_t>(d + 1)] += 2;
                break;
            }
        }
        --kraft;
    }
    // The rarest symbols take the longest codes.
    int i = 0;
    for (int d = limit; d > 0; --d)
        for (int k = 0; k < count[static_cast<std::size_t>(d)]; ++k)
            length[leaf[static_cast<std::size_t>(i++)].symbol] = static_cast<u8>(d);
}

// The canonical code for `length` (RFC 1951, 3.2.2).
void canonical_code(const u8* length, int n, Code& code) {
    std::array<u32, kMaxCodeBits + 2> count{}, next{};
    for (int s = 0; s < n; ++s)
        ++count[length[s]];
    count[0] = 0;
    u32 c = 0;
    for (int bits = 1; bits <= kMaxCodeBits; ++bits) {
        c = (c + count[static_cast<std::size_t>(bits - 1)]) << 1;
        next[static_cast<std::size_t>(bits)] = c;
    }
    for (int s = 0; s < n; ++s) {
        const int len = length[s];
        code.length[static_cast<std::size_t>(s)] = static_cast<u8>(len);
        if (len == 0) continue;
        const u32 v = next[static_cast<std::size_t>(len)]++;
        u32 reversed = 0;
        for (int b = 0; b < len; ++b)
            reversed |= ((v >> b) & 1u) << (len - 1 - b);
        code.bits[static_cast<std::size_t>(s)] = reversed;
    }
}

// ---- Bits out --------------------------------------------------------------

// Up to 56 bits between flushes; a flush stores eight bytes and keeps the
// last partial byte, so the output needs eight bytes of slack.
struct BitWriter {
    u8* out;
    u64 acc = 0;
    int n = 0;

    void put(u64 value, int bits) {
        acc |= value << n;
        n += bits;
    }
    void flush() {
        if constexpr (std::endian::native == std::endian::little) {
            std::memcpy(out, &acc, sizeof acc);
        } else {
            for (int i = 0; i < 8; ++i)
                out[i] = static_cast<u8>(acc >> (8 * i));
        }
        out += n >> 3;
        acc >>= n & ~7;
        n &= 7;
    }
    void put_flush(u64 value, int bits) {
        put(value, bits);
        flush();
    }
    void put(const Code& code, u32 symbol) { put_flush(code.bits[symbol], code.length[symbol]); }
    void align() {
        flush();
        if (n > 0) *out++ = static_cast<u8>(acc);
        n = 0;
        acc = 0;
    }
};

// ---- Tokens ----------------------------------------------------------------

// A literal byte is one token; a match is two, with its symbols and extra
// bits worked out once: kMatch | length symbol - 257 | length extra << 5 |
// distance symbol << 10, then the distance's extra bits. Sixteen bits a
// token keep a frame's tokens in half the cache.
using Token = std::uint16_t;
constexpr Token kMatch = 0x8000;

struct MatchTokens {
    Token head, distance_extra;
};

constexpr MatchTokens match_tokens(int len, int dist) {
    const SymbolBits l = length_symbol(len), d = distance_symbol(dist);
    return {static_cast<Token>(kMatch | (l.symbol - 257) | l.extra_of << 5 | d.symbol << 10),
            static_cast<Token>(d.extra_of)};
}

// Extra bits by symbol: the rule behind length_symbol and distance_symbol.
constexpr std::array<u8, 29> kLengthExtra = [] {
    std::array<u8, 29> e{};
    for (int i = 8; i < 28; ++i)
        e[static_cast<std::size_t>(i)] = static_cast<u8>(i / 4 - 1);
    return e;
}();
constexpr std::array<u8, kDistSymbols> kDistanceExtra = [] {
    std::array<u8, kDistSymbols> e{};
    for (int i = 4; i < kDistSymbols; ++i)
        e[static_cast<std::size_t>(i)] = static_cast<u8>(i / 2 - 1);
    return e;
}();
static_assert(kLengthExtra[length_symbol(227).symbol - 257] == length_symbol(227).extra);
static_assert(kLengthExtra[length_symbol(11).symbol - 257] == length_symbol(11).extra);
static_assert(kDistanceExtra[distance_symbol(24577).symbol] == distance_symbol(24577).extra);
static_assert(kDistanceExtra[distance_symbol(5).symbol] == distance_symbol(5).extra);

constexpr int kHashBits = 14;
// A block (its own Huffman codes) is whole rows, about this many bytes of
// input: the statistics of a frame change from top to bottom.
constexpr std::size_t kBlockBytes = std::size_t{1} << 16;

struct Counts {
    std::array<u32, kLitLenSymbols> lit{};
    std::array<u32, kDistSymbols> dist{};
};

struct Block {
    std::size_t first, last; // tokens
    Counts counts;
};

struct Scratch {
    std::vector<std::int32_t> table;
    std::vector<Token> tokens;
    std::vector<Block> blocks;
    std::vector<u8> stream; // sized for the worst case, which is never zeroed again
};
thread_local Scratch scratch;

inline u64 load64(const unsigned char* p) {
    u64 v;
    std::memcpy(&v, p, sizeof v);
    if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap64(v);
    return v;
}

inline u64 load48(const unsigned char* p) {
    return load64(p) & ((u64{1} << 48) - 1);
}

// How far the bytes at `from` repeat at `pos` (from < pos), up to `limit`;
// the first six are known equal.
inline std::size_t match_length(const unsigned char* data, std::size_t pos, std::size_t from,
                                std::size_t limit) {
    std::size_t len = 6;
    for (; len + 8 <= limit; len += 8) {
        const u64 diff = load64(data + pos + len) ^ load64(data + from + len);
        if (diff != 0) return len + static_cast<std::size_t>(std::countr_zero(diff)) / 8;
    }
    while (len < limit && data[pos + len] == data[from + len])
        ++len;
    return len;
}

// Matches start at pixels, are at least two pixels (and six bytes) long and
// end at a pixel, within the row: the filter bytes stay literals and the
// probes stay aligned. Each block's symbols are counted on the way.
void tokenize(const unsigned char* data, std::size_t rows, std::size_t row_bytes,
              std::size_t pixel_bytes, Scratch& s) {
    s.table.assign(std::size_t{1} << kHashBits, -1);
    s.tokens.resize(rows * row_bytes);
    s.blocks.clear();
    Token* token = s.tokens.data();
    const std::size_t total = rows * row_bytes;
    const std::size_t min_len = std::max<std::size_t>(2 * pixel_bytes, 6);
    const std::size_t rows_per_block = std::max<std::size_t>(1, kBlockBytes / row_bytes);
    Counts* c = nullptr;
    for (std::size_t r = 0; r < rows; ++r) {
        if (r % rows_per_block == 0) {
            const std::size_t at = static_cast<std::size_t>(token - s.tokens.data());
            if (!s.blocks.empty()) s.blocks.back().last = at;
            s.blocks.push_back({at, at, {}});
            c = &s.blocks.back().counts;
        }
        const std::size_t row = r * row_bytes, end = row + row_bytes;
        ++c->lit[data[row]];
        *token++ = data[row];
        std::size_t pos = row + 1;
        while (pos < end) {
            if (pos + 8 <= total && pos + min_len <= end) {
                const u64 key = load48(data + pos);
                const std::size_t h = (key * 0x9E3779B97F4A7C15ull) >> (64 - kHashBits);
                const std::int32_t cand = s.table[h];
                s.table[h] = static_cast<std::int32_t>(pos);
                if (cand >= 0 && pos - static_cast<std::size_t>(cand) <= kWindow &&
                    load48(data + cand) == key) {
                    const std::size_t from = static_cast<std::size_t>(cand);
                    std::size_t len =
                        match_length(data, pos, from, std::min<std::size_t>(kMaxMatch, end - pos));
                    len -= len % pixel_bytes;
                    if (len >= min_len) {
                        const MatchTokens t =
                            match_tokens(static_cast<int>(len), static_cast<int>(pos - from));
                        ++c->lit[257 + (t.head & 31)];
                        ++c->dist[(t.head >> 10) & 31];
                        *token++ = t.head;
                        *token++ = t.distance_extra;
                        pos += len;
                        continue;
                    }
                }
            }
            for (std::size_t i = 0; i < pixel_bytes; ++i) {
                ++c->lit[data[pos + i]];
                *token++ = data[pos + i];
            }
            pos += pixel_bytes;
        }
    }
    s.blocks.back().last = static_cast<std::size_t>(token - s.tokens.data());
}

// ---- Blocks ----------------------------------------------------------------

constexpr std::array<int, 19> kCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                  11, 4,  12, 3, 13, 2, 14, 1, 15};

// The block's header: its two codes, as code lengths run-length coded with
// a third code (RFC 1951, 3.2.7).
void write_codes(const Counts& counts, bool final, Code& lit, Code& dist, BitWriter& w) {
    std::array<u32, kLitLenSymbols> lit_freq = counts.lit;
    lit_freq[kEndOfBlock] = 1;
    std::array<u8, kLitLenSymbols + kDistSymbols> lengths{};
    code_lengths(lit_freq.data(), kLitLenSymbols, kMaxCodeBits, lengths.data());
    int hlit = kLitLenSymbols;
    while (hlit > 257 && lengths[static_cast<std::size_t>(hlit - 1)] == 0)
        --hlit;
    std::array<u8, kDistSymbols> dist_len{};
    code_lengths(counts.dist.data(), kDistSymbols, kMaxCodeBits, dist_len.data());
    int hdist = kDistSymbols;
    while (hdist > 1 && dist_len[static_cast<std::size_t>(hdist - 1)] == 0)
        --hdist;
    canonical_code(lengths.data(), kLitLenSymbols, lit);
    canonical_code(dist_len.data(), kDistSymbols, dist);
    // One sequence of code lengths, literal/length then distance.
    std::copy(dist_len.begin(), dist_len.begin() + hdist, lengths.begin() + hlit);
    const int total = hlit + hdist;
    struct Run {
        u8 symbol, extra;
    };
    std::array<Run, kLitLenSymbols + kDistSymbols> runs{};
    int n_runs = 0;
    std::array<u32, 19> clen_freq{};
    auto emit = [&](int symbol, int extra) {
        runs[static_cast<std::size_t>(n_runs++)] = {static_cast<u8>(symbol),
                                                    static_cast<u8>(extra)};
        ++clen_freq[static_cast<std::size_t>(symbol)];
    };
    for (int i = 0; i < total;) {
        const u8 v = lengths[static_cast<std::size_t>(i)];
        int run = 1;
        while (i + run < total && lengths[static_cast<std::size_t>(i + run)] == v)
            ++run;
        i += run;
        if (v == 0) {
            for (; run >= 11; run -= std::min(run, 138))
                emit(18, std::min(run, 138) - 11);
            if (run >= 3) {
                emit(17, run - 3);
                run = 0;
            }
            for (; run > 0; --run)
                emit(0, 0);
        } else {
            emit(v, 0);
            for (--run; run >= 3; run -= std::min(run, 6))
                emit(16, std::min(run, 6) - 3);
            for (; run > 0; --run)
                emit(v, 0);
        }
    }
    std::array<u8, 19> clen_len{};
    code_lengths(clen_freq.data(), 19, kMaxCodeLenBits, clen_len.data());
    Code clen;
    canonical_code(clen_len.data(), 19, clen);
    auto clen_at = [&](int i) {
        return clen_len[static_cast<std::size_t>(kCodeLengthOrder[static_cast<std::size_t>(i)])];
    };
    int hclen = 19;
    while (hclen > 4 && clen_at(hclen - 1) == 0)
        --hclen;

    w.put(final ? 1u : 0u, 1);
    w.put(2, 2); // dynamic Huffman codes
    w.put(static_cast<u32>(hlit - 257), 5);
    w.put(static_cast<u32>(hdist - 1), 5);
    w.put_flush(static_cast<u32>(hclen - 4), 4);
    for (int i = 0; i < hclen; ++i)
        w.put_flush(clen_at(i), 3);
    for (int i = 0; i < n_runs; ++i) {
        const Run r = runs[static_cast<std::size_t>(i)];
        w.put(clen, r.symbol);
        if (r.symbol >= 16) w.put_flush(r.extra, r.symbol == 16 ? 2 : r.symbol == 17 ? 3 : 7);
    }
}

void write_block(const Token* first, const Token* last, const Counts& counts, bool final,
                 BitWriter& w) {
    Code lit, dist;
    write_codes(counts, final, lit, dist, w);
    for (const Token* t = first; t != last; ++t) {
        const u32 v = *t;
        if ((v & kMatch) == 0) {
            w.put(lit, v);
            continue;
        }
        const u32 ls = v & 31, ds = (v >> 10) & 31;
        w.put(lit.bits[257 + ls], lit.length[257 + ls]);
        w.put((v >> 5) & 31, kLengthExtra[ls]);
        w.put(dist.bits[ds], dist.length[ds]);
        w.put_flush(*++t, kDistanceExtra[ds]);
    }
    w.put(lit, kEndOfBlock);
}

} // namespace

void deflate_rows(const unsigned char* data, std::size_t rows, std::size_t row_bytes,
                  std::size_t pixel_bytes, std::vector<unsigned char>& out) {
    if (data == nullptr || rows == 0 || row_bytes < 1 || pixel_bytes == 0 ||
        (row_bytes - 1) % pixel_bytes != 0 || rows > (std::size_t{1} << 31) / row_bytes)
        throw std::invalid_argument("deflate_rows: bad image shape");
    Scratch& s = scratch;
    tokenize(data, rows, row_bytes, pixel_bytes, s);
    // A literal's code is at most 15 bits and a match's four fields at most
    // 48 bits for its six or more bytes: under two bytes out per byte in,
    // plus each block's header (under 600 bytes), the zlib framing and the
    // bit writer's slack.
    const std::size_t total = rows * row_bytes;
    const std::size_t bound = 2 * total + 640 * s.blocks.size() + 32;
    if (s.stream.size() < bound) s.stream.resize(bound);
    u8* const begin = s.stream.data();
    begin[0] = 0x78; // deflate, 32 KiB window
    begin[1] = 0x01; // fastest; (0x78 << 8 | 0x01) % 31 == 0
    BitWriter w{begin + 2};
    for (std::size_t b = 0; b < s.blocks.size(); ++b) {
        const Block& k = s.blocks[b];
        write_block(s.tokens.data() + k.first, s.tokens.data() + k.last, k.counts,
                    b + 1 == s.blocks.size(), w);
    }
    w.align();
    const uLong sum = adler32(adler32(0L, Z_NULL, 0), data, static_cast<uInt>(total));
    for (int shift = 24; shift >= 0; shift -= 8)
        *w.out++ = static_cast<u8>(sum >> shift);
    out.insert(out.end(), begin, w.out);
}

} // namespace knot
