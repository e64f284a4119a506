// Music files the tests write themselves, byte by byte from the formats'
// definitions: a RIFF WAV of any format tag, rate, channels and bit depth,
// and a 4-channel "M.K." Protracker MOD with one looped 8-bit sample.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace knot::test {

inline void put_le(std::string& out, std::uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i)
        out += static_cast<char>((v >> (8 * i)) & 0xff);
}

inline void put_be16(std::string& out, std::uint32_t v) {
    out += static_cast<char>((v >> 8) & 0xff);
    out += static_cast<char>(v & 0xff);
}

// A WAV file: format tag 1 (PCM) or 3 (IEEE float), data as given.
inline std::string wav_file(int tag, int channels, int rate, int bits, const std::string& data) {
    std::string out = "RIFF";
    put_le(out, static_cast<std::uint32_t>(36 + data.size()), 4);
    out += "WAVEfmt ";
    put_le(out, 16, 4);
    put_le(out, static_cast<std::uint32_t>(tag), 2);
    put_le(out, static_cast<std::uint32_t>(channels), 2);
    put_le(out, static_cast<std::uint32_t>(rate), 4);
    put_le(out, static_cast<std::uint32_t>(rate * channels * bits / 8), 4);
    put_le(out, static_cast<std::uint32_t>(channels * bits / 8), 2);
    put_le(out, static_cast<std::uint32_t>(bits), 2);
    out += "data";
    put_le(out, static_cast<std::uint32_t>(data.size()), 4);
    return out + data;
}

// 16-bit PCM WAV of interleaved samples.
inline std::string wav16(int channels, int rate, const std::vector<int>& samples) {
    std::string data;
    for (const int s : samples)
        put_le(data, static_cast<std::uint32_t>(s) & 0xffff, 2);
    return wav_file(1, channels, rate, 16, data);
}

// One note of a MOD pattern.
struct ModNote {
    int row = 0;
    int channel = 0;
    int sample = 0; // 1..31, 0: none
    int period = 0; // Amiga period, 0: none (428 is C-2)
    int effect = 0; // 0x0..0xF
    int param = 0;
};

// A "M.K." MOD: title, sample 1 a looped 64-byte square wave (+64 / -64) at
// volume 64, the order list `orders`, and `patterns` patterns of 64 rows x 4
// channels holding `notes[p]`. Default tempo: speed 6, 125 bpm.
inline std::string mod_file(const std::string& title, const std::vector<int>& orders,
                            const std::vector<std::vector<ModNote>>& notes) {
    std::string out = title.substr(0, 20);
    out.resize(20, '\0');
    for (int s = 1; s <= 31; ++s) {
        std::string name = s == 1 ? "square" : "";
        name.resize(22, '\0');
        out += name;
        put_be16(out, s == 1 ? 32 : 0); // length in words
        out += '\0';                    // finetune
        out += static_cast<char>(s == 1 ? 64 : 0);
        put_be16(out, 0);               // loop start (words)
        put_be16(out, s == 1 ? 32 : 1); // loop length (words); 1: no loop
    }
    out += static_cast<char>(orders.size());
    out += static_cast<char>(127);
    std::string table(128, '\0');
    for (std::size_t i = 0; i < orders.size(); ++i)
        table[i] = static_cast<char>(orders[i]);
    out += table + "M.K.";
    for (const auto& pattern : notes) {
        std::string cells(64 * 4 * 4, '\0');
        for (const ModNote& n : pattern) {
            const std::size_t at = static_cast<std::size_t>((n.row * 4 + n.channel) * 4);
            cells[at] = static_cast<char>((n.sample & 0xf0) | ((n.period >> 8) & 0x0f));
            cells[at + 1] = static_cast<char>(n.period & 0xff);
            cells[at + 2] = static_cast<char>(((n.sample & 0x0f) << 4) | (n.effect & 0x0f));
            cells[at + 3] = static_cast<char>(n.param);
        }
        out += cells;
    }
    for (int i = 0; i < 64; ++i)
        out += static_cast<char>(i < 32 ? 64 : -64);
    return out;
}

// The tests' song: pattern 0 has a note at row 8; pattern 1 a note with
// speed 3 (F03) at row 0 and a pattern break (D00) at row 15, after which the
// song is over: 64 rows x 6 ticks + 16 rows x 3 ticks = 432 ticks of 20 ms.
inline std::string test_mod() {
    return mod_file("knot test", {0, 1},
                    {{{8, 0, 1, 428, 0, 0}}, {{0, 0, 1, 320, 0xF, 3}, {15, 1, 0, 0, 0xD, 0}}});
}

} // namespace knot::test
