// Music files the tests write themselves, byte by byte from the formats'
// definitions: a RIFF WAV of any format tag, rate, channels and bit depth,
// IMA and MS ADPCM WAVs, Ogg pages and Vorbis headers, and a 4-channel "M.K." Protracker MOD with
// one looped 8-bit sample.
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

// A WAV file of a 'fmt ' chunk holding `fmt` and a data chunk holding `data`.
inline std::string riff_wav(const std::string& fmt, const std::string& data) {
    std::string out = "RIFF";
    put_le(out, static_cast<std::uint32_t>(4 + 8 + fmt.size() + 8 + data.size()), 4);
    out += "WAVEfmt ";
    put_le(out, static_cast<std::uint32_t>(fmt.size()), 4);
    out += fmt + "data";
    put_le(out, static_cast<std::uint32_t>(data.size()), 4);
    return out + data;
}

// A fmt chunk's first 16 bytes: format tag, channels, rate, bytes a second,
// block size, bits a sample.
inline std::string fmt_fields(int tag, int channels, int rate, std::int64_t byte_rate,
                              int block_align, int bits) {
    std::string fmt;
    put_le(fmt, static_cast<std::uint32_t>(tag), 2);
    put_le(fmt, static_cast<std::uint32_t>(channels), 2);
    put_le(fmt, static_cast<std::uint32_t>(rate), 4);
    put_le(fmt, static_cast<std::uint32_t>(byte_rate), 4);
    put_le(fmt, static_cast<std::uint32_t>(block_align), 2);
    put_le(fmt, static_cast<std::uint32_t>(bits), 2);
    return fmt;
}

// A WAV file: format tag 1 (PCM) or 3 (IEEE float), data as given.
inline std::string wav_file(int tag, int channels, int rate, int bits, const std::string& data) {
    return riff_wav(fmt_fields(tag, channels, rate,
                               static_cast<std::int64_t>(rate) * channels * bits / 8,
                               channels * bits / 8, bits),
                    data);
}

// An ADPCM WAV (4 bits a sample) of format tag 0x11 (IMA) or 2 (MS): `data`
// is whole blocks of block_align bytes of per_block samples a channel;
// `extra` follows the samples per block in the fmt chunk.
inline std::string adpcm_wav(int tag, int channels, int rate, int block_align, int per_block,
                             const std::string& extra, const std::string& data) {
    std::string fmt =
        fmt_fields(tag, channels, rate, static_cast<std::int64_t>(rate) * block_align / per_block,
                   block_align, 4);
    put_le(fmt, static_cast<std::uint32_t>(2 + extra.size()), 2); // extra bytes
    put_le(fmt, static_cast<std::uint32_t>(per_block), 2);
    return riff_wav(fmt + extra, data);
}

// An IMA ADPCM WAV: each block a 4-byte header a channel (first sample, step
// index, 0) and then 4-byte groups of 8 samples, channel after channel.
inline std::string ima_adpcm_wav(int channels, int rate, int block_align, const std::string& data) {
    return adpcm_wav(0x11, channels, rate, block_align, (block_align / channels - 4) * 2 + 1, "",
                     data);
}

// An MS ADPCM WAV with the 7 standard coefficient pairs: each block a 7-byte
// header a channel (predictor, delta, sample 1, sample 2, each field channel
// after channel) and then nibbles, high first, channel after channel.
inline std::string ms_adpcm_wav(int channels, int rate, int block_align, const std::string& data) {
    std::string pairs;
    put_le(pairs, 7, 2);
    for (const int c : {256, 0, 512, -256, 0, 0, 192, 64, 240, 0, 460, -208, 392, -232})
        put_le(pairs, static_cast<std::uint32_t>(c) & 0xffff, 2);
    return adpcm_wav(2, channels, rate, block_align,
                     (block_align - 7 * channels) * 2 / channels + 2, pairs, data);
}

// 16-bit PCM WAV of interleaved samples.
inline std::string wav16(int channels, int rate, const std::vector<int>& samples) {
    std::string data;
    for (const int s : samples)
        put_le(data, static_cast<std::uint32_t>(s) & 0xffff, 2);
    return wav_file(1, channels, rate, 16, data);
}

// Bits packed as Vorbis packs them: each value's low bit first, bytes
// filled from their low bit.
struct VorbisBits {
    std::string bytes;
    int used = 8; // bits of the last byte taken
    void put(std::uint32_t v, int n) {
        for (int i = 0; i < n; ++i) {
            if (used == 8) {
                bytes += '\0';
                used = 0;
            }
            if ((v >> i) & 1) bytes.back() = static_cast<char>(bytes.back() | (1 << used));
            ++used;
        }
    }
};

// Ogg's CRC-32: polynomial 0x04c11db7, not reflected, from 0.
inline std::uint32_t ogg_crc(const std::string& page) {
    std::uint32_t crc = 0;
    for (const char c : page) {
        crc ^= static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 24;
        for (int k = 0; k < 8; ++k)
            crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04c11db7u : crc << 1;
    }
    return crc;
}

// One Ogg page of whole packets (flags: 2 the stream's first page, 4 its
// last), granule position 0, its checksum filled in.
inline std::string ogg_page(const std::vector<std::string>& packets, int flags, int sequence) {
    std::string lacing, body;
    for (const std::string& p : packets) {
        for (std::size_t left = p.size();; left -= 255) {
            lacing += static_cast<char>(left < 255 ? left : 255);
            if (left < 255) break;
        }
        body += p;
    }
    std::string page = "OggS";
    page += '\0';
    page += static_cast<char>(flags);
    page += std::string(8, '\0'); // granule position
    put_le(page, 0x6b6e6f74, 4);  // the stream's serial number
    put_le(page, static_cast<std::uint32_t>(sequence), 4);
    put_le(page, 0, 4); // the checksum, computed with these 4 bytes 0
    page += static_cast<char>(lacing.size());
    page += lacing + body;
    const std::uint32_t crc = ogg_crc(page);
    for (int i = 0; i < 4; ++i)
        page[static_cast<std::size_t>(22 + i)] = static_cast<char>((crc >> (8 * i)) & 0xff);
    return page;
}

// An Ogg Vorbis file of its three headers and no sound: the identification
// header (channels, rate, blocks of 256 and 2048) on the first page, the
// comment header and `setup` (the setup header's bits after "\x05vorbis")
// on the second and last.
inline std::string vorbis_headers(int channels, std::uint32_t rate, const std::string& setup) {
    std::string id = "\x01vorbis";
    put_le(id, 0, 4); // version
    id += static_cast<char>(channels);
    put_le(id, rate, 4);
    put_le(id, 0, 4); // bit rates: maximum, nominal, minimum
    put_le(id, 128000, 4);
    put_le(id, 0, 4);
    id += '\xb8'; // log2 of the block sizes: 8 (low nibble) and 11
    id += '\x01'; // framing
    std::string comment = "\x03vorbis";
    put_le(comment, 4, 4);
    comment += "knot";
    put_le(comment, 0, 4); // no comments
    comment += '\x01';
    return ogg_page({id}, 2, 0) + ogg_page({comment, "\x05vorbis" + setup}, 4, 1);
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

// One note of an XM or S3M pattern (channel 0, instrument 1).
struct TrackerNote {
    int row = 0;
    int note = 0; // XM: 1..96 (49 is C-4); S3M: octave * 16 + semitone (0x40 is C-4)
};

// An FT2 "Extended Module" (XM 1.04): 2 channels, one pattern of `rows` rows
// holding `notes`, played once (one order), default `speed` ticks a row and
// `bpm`; instrument 1 is one sample, a looped 64-byte 8-bit square wave
// (+64 / -64) at volume 64, panned to the centre (128).
inline std::string xm_file(const std::string& title, int rows, int speed, int bpm,
                           const std::vector<TrackerNote>& notes) {
    std::string out = "Extended Module: ";
    std::string name = title.substr(0, 20);
    name.resize(20, ' ');
    out += name + '\x1a';
    out += "knot test tracker   ";
    put_le(out, 0x0104, 2); // version
    put_le(out, 276, 4);    // header size, from here
    put_le(out, 1, 2);      // song length (orders)
    put_le(out, 0, 2);      // restart position
    put_le(out, 2, 2);      // channels
    put_le(out, 1, 2);      // patterns
    put_le(out, 1, 2);      // instruments
    put_le(out, 1, 2);      // linear frequencies
    put_le(out, static_cast<std::uint32_t>(speed), 2);
    put_le(out, static_cast<std::uint32_t>(bpm), 2);
    out += std::string(256, '\0'); // orders: pattern 0
    std::string cells;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < 2; ++c) {
            int note = 0;
            for (const TrackerNote& n : notes)
                if (n.row == r && c == 0) note = n.note;
            if (note == 0) {
                cells += '\x80'; // packed: nothing
            } else {
                cells += '\x83'; // packed: note and instrument
                cells += static_cast<char>(note);
                cells += '\x01';
            }
        }
    put_le(out, 9, 4); // pattern header size
    out += '\0';       // packing type
    put_le(out, static_cast<std::uint32_t>(rows), 2);
    put_le(out, static_cast<std::uint32_t>(cells.size()), 2);
    out += cells;
    std::string inst;
    put_le(inst, 263, 4); // instrument header size
    inst += std::string(22, '\0') + '\0';
    put_le(inst, 1, 2);  // samples
    put_le(inst, 40, 4); // sample header size
    inst += std::string(96 + 48 + 48 + 14, '\0');
    put_le(inst, 0, 2); // fadeout
    inst += std::string(22, '\0');
    put_le(inst, 64, 4); // length
    put_le(inst, 0, 4);  // loop start
    put_le(inst, 64, 4); // loop length
    inst += '\x40';      // volume 64
    inst += '\0';        // finetune
    inst += '\x01';      // forward loop, 8 bits
    inst += '\x80';      // panning: centre
    inst += '\0';        // relative note
    inst += '\0';
    inst += std::string(22, '\0');
    // Delta coded: +64, 31 times no change, -128 to -64, 31 times no change.
    for (int i = 0; i < 64; ++i)
        inst += static_cast<char>(i == 0 ? 64 : i == 32 ? -128 : 0);
    return out + inst;
}

// A Scream Tracker 3 module (S3M): channel 0 on the left, channel 1 on the
// right, one 64-row pattern holding `notes`, played once, initial `speed`
// and `tempo` (bpm); instrument 1 a looped 64-byte unsigned 8-bit square
// wave (192 / 64) at volume 64, 8363 Hz at C-4.
inline std::string s3m_file(const std::string& title, int speed, int tempo,
                            const std::vector<TrackerNote>& notes) {
    std::string out = title.substr(0, 27);
    out.resize(28, '\0');
    out += '\x1a';
    out += '\x10'; // type: S3M
    out += std::string(2, '\0');
    put_le(out, 2, 2);      // orders
    put_le(out, 1, 2);      // instruments
    put_le(out, 1, 2);      // patterns
    put_le(out, 0, 2);      // flags
    put_le(out, 0x1320, 2); // made with Scream Tracker 3.20
    put_le(out, 2, 2);      // unsigned samples
    out += "SCRM";
    out += '\x40'; // global volume
    out += static_cast<char>(speed);
    out += static_cast<char>(tempo);
    out += '\xb0'; // master volume 48, stereo
    out += '\0';   // no click removal
    out += '\0';   // no pan values
    out += std::string(8, '\0');
    put_le(out, 0, 2); // no special data
    std::string channels(32, '\xff');
    channels[0] = 0; // left 1
    channels[1] = 8; // right 1
    out += channels;
    out += '\0';        // order 0: pattern 0
    out += '\xff';      // the end
    put_le(out, 7, 2);  // the instrument at 7 * 16 = 112
    put_le(out, 12, 2); // the pattern at 12 * 16 = 192
    out.resize(112, '\0');
    out += '\x01'; // a sample
    out += std::string(12, '\0');
    out += '\0';
    put_le(out, 0, 2);  // its data's parapointer, filled in below
    put_le(out, 64, 4); // length
    put_le(out, 0, 4);  // loop begin
    put_le(out, 64, 4); // loop end
    out += '\x40';      // volume 64
    out += '\0';
    out += '\0';   // not packed
    out += '\x01'; // looped, mono, 8 bits
    put_le(out, 8363, 4);
    out += std::string(12, '\0');
    std::string name = "square";
    name.resize(28, '\0');
    out += name + "SCRS";
    std::string cells;
    for (int r = 0; r < 64; ++r) {
        for (const TrackerNote& n : notes)
            if (n.row == r) {
                cells += '\x20'; // channel 0: note and instrument
                cells += static_cast<char>(n.note);
                cells += '\x01';
            }
        cells += '\0'; // end of row
    }
    put_le(out, static_cast<std::uint32_t>(cells.size() + 2), 2);
    out += cells;
    out.resize((out.size() + 15) / 16 * 16, '\0');
    const std::size_t data = out.size() / 16;
    out[112 + 14] = static_cast<char>(data & 0xff);
    out[112 + 15] = static_cast<char>(data >> 8);
    for (int i = 0; i < 64; ++i)
        out += static_cast<char>(i < 32 ? 192 : 64);
    return out;
}

// An Impulse Tracker module (IT 2.14) in sample mode: channel 0 panned to
// the centre, one pattern of `rows` rows holding `notes`, played once,
// initial `speed` and `tempo`; sample 1 a looped 64-byte signed 8-bit square
// wave (+64 / -64) at volume 64. IT notes: 0 is C-0, 60 C-5.
inline std::string it_file(const std::string& title, int rows, int speed, int tempo,
                           const std::vector<TrackerNote>& notes) {
    std::string out = "IMPM";
    std::string name = title.substr(0, 25);
    name.resize(26, '\0');
    out += name;
    put_le(out, 0x1004, 2); // pattern highlight
    put_le(out, 2, 2);      // orders
    put_le(out, 0, 2);      // instruments
    put_le(out, 1, 2);      // samples
    put_le(out, 1, 2);      // patterns
    put_le(out, 0x0214, 2); // made with IT 2.14
    put_le(out, 0x0214, 2); // compatible with
    put_le(out, 1, 2);      // stereo, samples (no instruments)
    put_le(out, 0, 2);      // no message
    out += '\x80';          // global volume 128
    out += '\x30';          // mixing volume 48
    out += static_cast<char>(speed);
    out += static_cast<char>(tempo);
    out += '\x80'; // panning separation 128
    out += '\0';
    put_le(out, 0, 2); // message length
    put_le(out, 0, 4); // message offset
    put_le(out, 0, 4);
    out += std::string(64, '\x20'); // channel pans: centre
    out += std::string(64, '\x40'); // channel volumes: 64
    out += '\0';                    // order 0: pattern 0
    out += '\xff';                  // the end
    const std::size_t sample_at = out.size() + 8;
    put_le(out, static_cast<std::uint32_t>(sample_at), 4);
    const std::size_t pattern_at = sample_at + 80;
    put_le(out, static_cast<std::uint32_t>(pattern_at), 4);
    out += "IMPS";
    out += std::string(12, '\0');
    out += '\0';
    out += '\x40'; // global volume 64
    out += '\x11'; // a sample, 8 bits, looped
    out += '\x40'; // volume 64
    std::string sample_name = "square";
    sample_name.resize(26, '\0');
    out += sample_name;
    out += '\x01';      // signed
    out += '\x20';      // default pan (not used: bit 7 clear)
    put_le(out, 64, 4); // length
    put_le(out, 0, 4);  // loop begin
    put_le(out, 64, 4); // loop end
    put_le(out, 8363, 4);
    put_le(out, 0, 4);
    put_le(out, 0, 4);
    const std::size_t pointer_at = out.size();
    put_le(out, 0, 4);           // the sample's data, filled in below
    out += std::string(4, '\0'); // no vibrato
    std::string cells;
    for (int r = 0; r < rows; ++r) {
        for (const TrackerNote& n : notes)
            if (n.row == r) {
                cells += '\x81'; // channel 1 (0), a mask follows
                cells += '\x03'; // note and instrument
                cells += static_cast<char>(n.note);
                cells += '\x01';
            }
        cells += '\0'; // end of row
    }
    put_le(out, static_cast<std::uint32_t>(cells.size()), 2);
    put_le(out, static_cast<std::uint32_t>(rows), 2);
    put_le(out, 0, 4);
    out += cells;
    const std::size_t data = out.size();
    for (int i = 0; i < 4; ++i)
        out[pointer_at + static_cast<std::size_t>(i)] = static_cast<char>((data >> (8 * i)) & 0xff);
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
