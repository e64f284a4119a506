// The synth's song layout and renderer (see synth.hpp). Per voice, values that
// change slowly (envelope, pitch, filter coefficients, track parameters) are
// computed at the corners of 32-sample blocks counted from the note's start
// and stepped linearly in between; oscillators and the filter run per sample.
#include "engine/synth.hpp"
#include "splines/shown_path.hpp"

#include "engine/fixed_math.hpp"
#include "engine/hash.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace knot::synth {

namespace {

constexpr int kBlockShift = 5; // 32-sample blocks (two thirds of a millisecond)
constexpr std::int64_t kMaxRowsPerSpan = std::int64_t{1} << 20;
constexpr std::size_t kMaxEvents = std::size_t{1} << 22;

std::int64_t ms_to_samples(std::int32_t ms) {
    return std::int64_t{ms} * (kSampleRate / 1000);
}

Adsr envelope_of(const Instrument& in) {
    return {ms_to_samples(in.attack_ms), ms_to_samples(in.decay_ms), in.sustain,
            ms_to_samples(in.release_ms)};
}

} // namespace

Song compile_song(const Score& score, const std::vector<SongSpan>& spans) {
    Song song;
    song.score = score;
    for (const SongSpan& span : spans) {
        song.frames = std::max(song.frames, span.last + 1);
        const Section* section = nullptr;
        for (const Section& s : score.sections)
            if (s.scene == span.name) section = &s;
        if (!section)
            for (const Section& s : score.sections)
                if (s.scene == "default") section = &s;
        if (!section || span.last < span.first) continue;
        const std::int64_t begin = std::int64_t{span.first} * kSamplesPerFrame;
        const std::int64_t finish = (std::int64_t{span.last} + 1) * kSamplesPerFrame;
        for (const std::vector<int>& lane : section->lanes) {
            std::int64_t row = 0;
            for (std::size_t i = 0;
                 row < kMaxRowsPerSpan && begin + row_sample(score, row) < finish;
                 i = (i + 1) % lane.size()) {
                const Pattern& p = score.patterns[static_cast<std::size_t>(lane[i])];
                const Instrument& in = score.instruments[static_cast<std::size_t>(p.instrument)];
                const Adsr env = envelope_of(in);
                for (const PatternNote& n : p.notes) {
                    if (row + n.row >= kMaxRowsPerSpan) break;
                    const std::int64_t start = begin + row_sample(score, row + n.row);
                    if (start >= finish) break;
                    std::int64_t gate =
                        begin + row_sample(score, std::min(row + n.row + n.rows, kMaxRowsPerSpan)) -
                        start;
                    gate = std::min(gate, finish - start);
                    if (in.oneshot) gate = env.attack + env.decay;
                    if (song.events.size() >= kMaxEvents) break;
                    NoteEvent e;
                    e.start = start;
                    e.gate = gate;
                    e.end = start + adsr_length(env, gate);
                    e.velocity = n.velocity;
                    e.instrument = p.instrument;
                    e.count = n.count;
                    e.midi = n.midi;
                    song.events.push_back(e);
                }
                row += p.rows;
            }
        }
    }
    std::stable_sort(song.events.begin(), song.events.end(),
                     [](const NoteEvent& a, const NoteEvent& b) { return a.start < b.start; });
    for (std::size_t i = 0; i < song.events.size(); ++i) {
        song.events[i].seed = hash32(static_cast<std::uint32_t>(i) + 0x9e3779b9u);
        song.longest = std::max(song.longest, song.events[i].end - song.events[i].start);
    }
    return song;
}

BeatRow beat_row_at(const Score& score, Frame frame) {
    const std::int64_t sample = std::int64_t{std::max(frame, Frame{0})} * kSamplesPerFrame;
    std::int64_t lo = 0, hi = kMaxRowsPerSpan; // the last row starting at or before `sample`
    while (lo < hi) {
        const std::int64_t mid = (lo + hi + 1) / 2;
        if (row_sample(score, mid) <= sample)
            lo = mid;
        else
            hi = mid - 1;
    }
    return {lo * 1000 / score.rows_per_beat_milli, lo};
}

std::int32_t Renderer::Curve::at(Frame f) const {
    if (per_frame.empty()) return constant;
    const std::size_t i = static_cast<std::size_t>(
        std::clamp<std::int64_t>(f, 0, static_cast<std::int64_t>(per_frame.size()) - 1));
    return per_frame[i];
}

Renderer::Renderer(const Song& song, const TrackSet* tracks, EvalMode mode,
                   const std::string& score_name)
    : song_(song), dry_(kFrameValues, 0) {
    const Score& score = song.score;
    const auto bind = [&](const Param& p, bool hz, std::int32_t lo, std::int32_t hi) {
        Curve c;
        c.constant = p.value;
        if (p.track.empty()) return c;
        const std::string where = shown_path(score_name) + ":" + std::to_string(p.line) + ":" +
                                  std::to_string(p.column) + ": error: ";
        const int index = tracks ? tracks->find(p.track) : -1;
        if (index < 0)
            throw std::runtime_error(where + "unknown track '" + p.track +
                                     "' (expected a track of the track file)");
        const Track& t = tracks->tracks[static_cast<std::size_t>(index)];
        if (t.dims != 1 || t.angle)
            throw std::runtime_error(
                where + "track '" + p.track +
                "' is not a plain 1-dimensional track (expected dims=1, no angle)");
        c.per_frame.resize(static_cast<std::size_t>(song.frames) + 2);
        std::vector<TrackValue> raws(c.per_frame.size());
        sample_frames(t, 0, raws.size(), mode, raws.data());
        for (std::size_t f = 0; f < c.per_frame.size(); ++f) {
            const std::int64_t raw = raws[f][0];
            // Through the track's own Q format: Hz are whole units, levels Q15.
            const std::int64_t v = !hz       ? raw * (std::int64_t{1} << (15 - t.q))
                                   : t.q > 0 ? round_shift(raw, t.q)
                                             : raw;
            c.per_frame[f] = static_cast<std::int32_t>(std::clamp<std::int64_t>(v, lo, hi));
        }
        return c;
    };
    for (const Instrument& in : score.instruments)
        bound_.push_back({bind(in.pulse_width, false, 0, kQ15),
                          bind(in.cutoff, true, kMinCutoffHz, kMaxCutoffHz),
                          bind(in.resonance, false, 0, kQ15), bind(in.volume, false, 0, kQ15)});
    volume_ = bind(score.volume, false, 0, 2 * kQ15);
    if (score.echo_rows > 0) {
        echo_delay_ = row_sample(score, score.echo_rows);
        send_.assign(static_cast<std::size_t>(echo_delay_ * score.echo_taps + kSamplesPerFrame), 0);
    }
}

namespace {

// What one 16-sample block of a voice needs, fixed for the block.
struct BlockParams {
    int count = 1; // oscillators (notes of the chord)
    std::array<std::uint32_t, kMaxChord> inc{}, inc2{};
    std::uint32_t width = 0;
    std::int32_t f_q30 = 0, q_q30 = 0;
    std::int32_t env0 = 0,
                 env_step = 0; // level at the block's start, and its change over the block
    std::int64_t left = 0, right = 0, send = 0; // amplitude x pan (x echo send), Q15
    bool detune = false;
    std::int32_t noise = 0;
};

template <Wave W> std::int32_t oscillate(std::uint32_t phase, std::uint32_t width, Lfsr& noise) {
    if constexpr (W == Wave::saw)
        return osc_saw(phase);
    else if constexpr (W == Wave::square)
        return osc_square(phase, width);
    else if constexpr (W == Wave::triangle)
        return osc_triangle(phase);
    else if constexpr (W == Wave::sine)
        return osc_sine(phase);
    else
        return noise.next();
}

// Samples k0..k1-1 of a block (k counts from the block's start): oscillator(s),
// noise, filter, DC blocker, envelope and the mix. dry/send null: state only.
template <Wave W, FilterMode F>
void run_block(Voice& voice, const BlockParams& b, int k0, int k1, std::int32_t* dry,
               std::int32_t* send) {
    // The state in locals: the stores to dry and send could alias it otherwise.
    Voice v = voice;
    for (int k = k0; k < k1; ++k) {
        std::int32_t o = 0;
        if constexpr (W == Wave::noise) {
            o = v.noise.next();
        } else {
            for (int c = 0; c < b.count; ++c) {
                o += oscillate<W>(v.phase[static_cast<std::size_t>(c)], b.width, v.noise);
                v.phase[static_cast<std::size_t>(c)] += b.inc[static_cast<std::size_t>(c)];
            }
            if (b.detune) {
                std::int32_t o2 = 0;
                for (int c = 0; c < b.count; ++c) {
                    o2 += oscillate<W>(v.phase2[static_cast<std::size_t>(c)], b.width, v.noise);
                    v.phase2[static_cast<std::size_t>(c)] += b.inc2[static_cast<std::size_t>(c)];
                }
                o = (o + o2) >> 1;
            }
        }
        if (W != Wave::noise && b.noise > 0)
            o += static_cast<std::int32_t>((std::int64_t{v.noise.next() - o} * b.noise) >> 15);
        if constexpr (F != FilterMode::off) {
            svf_step(v.svf, o, b.f_q30, b.q_q30);
            o = svf_out(F == FilterMode::low    ? v.svf.low
                        : F == FilterMode::band ? v.svf.band
                                                : v.svf.high);
        }
        o = dc_block(v.dc, o);
        if (!dry) continue;
        const std::int64_t level = b.env0 + ((std::int64_t{b.env_step} * k) >> kBlockShift);
        const std::int64_t a = (std::int64_t{o} * level) >> 15;
        const std::size_t i = static_cast<std::size_t>(k - k0);
        dry[2 * i] += static_cast<std::int32_t>((a * b.left) >> 15);
        dry[2 * i + 1] += static_cast<std::int32_t>((a * b.right) >> 15);
        send[i] += static_cast<std::int32_t>((a * b.send) >> 15);
    }
    voice = v;
}

using BlockFn = void (*)(Voice&, const BlockParams&, int, int, std::int32_t*, std::int32_t*);
template <Wave W> constexpr std::array<BlockFn, kFilterModeCount> block_row() {
    return {run_block<W, FilterMode::off>, run_block<W, FilterMode::low>,
            run_block<W, FilterMode::band>, run_block<W, FilterMode::high>};
}
// One inner loop per (wave, filter): the choice is made once a block, not a sample.
constexpr std::array<std::array<BlockFn, kFilterModeCount>, kWaveCount> kBlockFns = {
    block_row<Wave::saw>(), block_row<Wave::square>(), block_row<Wave::triangle>(),
    block_row<Wave::sine>(), block_row<Wave::noise>()};

} // namespace

void Renderer::run_voice(Voice& v, std::int64_t from, std::int64_t to, std::int32_t* dry,
                         std::int32_t* send) {
    const NoteEvent& e = song_.events[v.event];
    const Instrument& in = song_.score.instruments[static_cast<std::size_t>(e.instrument)];
    const Bound& bound = bound_[static_cast<std::size_t>(e.instrument)];
    const Adsr env = envelope_of(in);
    const PanGains pan = pan_gains(in.pan);
    const std::int64_t sweep_len = ms_to_samples(in.sweep_ms);
    const std::int64_t arp_len = ms_to_samples(in.arp_ms);
    const BlockFn fn =
        kBlockFns[static_cast<std::size_t>(in.wave)][static_cast<std::size_t>(in.filter)];
    // A parameter at an absolute sample: linear between the frame's two values
    // (frame f, `into` samples into it).
    Frame f = 0;
    std::int64_t into = 0;
    const auto param = [&f, &into](const Curve& c) -> std::int32_t {
        if (c.per_frame.empty()) return c.constant;
        const std::int64_t a = c.at(f), z = c.at(f + 1);
        return static_cast<std::int32_t>(a + (z - a) * into / kSamplesPerFrame);
    };
    constexpr std::int64_t kBlock = std::int64_t{1} << kBlockShift;
    std::int64_t s = from;
    while (s < to) {
        // The block holding v.pos, counted from the note's start.
        const std::int64_t p0 = v.pos >> kBlockShift << kBlockShift;
        const std::int64_t s0 = s - (v.pos - p0); // the block's first sample
        const int k0 = static_cast<int>(v.pos - p0);
        const int k1 = static_cast<int>(std::min<std::int64_t>(kBlock, k0 + (to - s)));
        f = static_cast<Frame>(s0 / kSamplesPerFrame);
        into = s0 - std::int64_t{f} * kSamplesPerFrame;
        BlockParams b;
        b.env0 = adsr_level(env, p0, e.gate);
        b.env_step = adsr_level(env, p0 + kBlock, e.gate) - b.env0;
        const int shift = in.arp.empty()
                              ? 0
                              : in.arp[static_cast<std::size_t>(
                                    (p0 / arp_len) % static_cast<std::int64_t>(in.arp.size()))];
        // The pitch sweep of drums: a multiple of the pitch falling to 1 (Q8).
        std::int64_t sweep = kFactorOne;
        if (p0 < sweep_len) {
            const std::int64_t r = (sweep_len - p0) * kQ15 / sweep_len; // 1 -> 0, Q15
            sweep = kFactorOne + (((in.sweep - kFactorOne) * ((r * r) >> 15)) >> 15);
        }
        b.count = e.count;
        for (std::size_t c = 0; c < static_cast<std::size_t>(e.count); ++c) {
            const std::int64_t i =
                (std::int64_t{note_increment(std::clamp(e.midi[c] + shift, 0, 131))} * sweep) >>
                kFactorShift;
            b.inc[c] = static_cast<std::uint32_t>(std::min<std::int64_t>(i, 0x7FFFFFFF));
            b.inc2[c] = static_cast<std::uint32_t>(
                std::min<std::int64_t>(i + ((i * in.detune) >> 15), 0x7FFFFFFF));
        }
        b.detune = in.detune > 0;
        b.noise = in.noise;
        b.width = static_cast<std::uint32_t>(
            std::min<std::int64_t>(std::int64_t{param(bound.pulse_width)} << 17, 0xFFFFFFFF));
        if (in.filter != FilterMode::off) {
            b.f_q30 = svf_frequency_q30(
                param(bound.cutoff) +
                static_cast<std::int32_t>((std::int64_t{in.env_cutoff} * b.env0) >> 15));
            b.q_q30 = svf_damping_q30(param(bound.resonance));
        }
        if (dry) {
            const std::int64_t amp = (std::int64_t{param(bound.volume)} * e.velocity) >> 15;
            b.left = (amp * pan.left) >> 15;
            b.right = (amp * pan.right) >> 15;
            b.send = (amp * in.echo) >> 15;
        }
        const std::size_t at = static_cast<std::size_t>(s - from);
        fn(v, b, k0, k1, dry ? dry + 2 * at : nullptr, dry ? send + at : nullptr);
        v.pos += k1 - k0;
        s += k1 - k0;
    }
}

void Renderer::mix_frame(Frame j) {
    const std::int64_t fs = std::int64_t{j} * kSamplesPerFrame, fe = fs + kSamplesPerFrame;
    std::fill(dry_.begin(), dry_.end(), 0);
    std::int32_t send[kSamplesPerFrame] = {};
    const std::vector<NoteEvent>& ev = song_.events;
    auto e = std::lower_bound(ev.begin(), ev.end(), fs - song_.longest,
                              [](const NoteEvent& n, std::int64_t s) { return n.start < s; });
    std::vector<Voice> next;
    std::size_t ai = 0;
    for (; e != ev.end() && e->start < fe; ++e) {
        if (e->end <= fs) continue;
        const std::size_t index = static_cast<std::size_t>(e - ev.begin());
        while (ai < active_.size() && active_[ai].event < index)
            ++ai;
        Voice v;
        if (ai < active_.size() && active_[ai].event == index) {
            v = active_[ai];
        } else {
            // A note that began before this frame and was not heard: catch up
            // from its own start, so its state is what playing would have left.
            v.event = index;
            v.noise = Lfsr(e->seed);
            if (e->start < fs) run_voice(v, e->start, fs, nullptr, nullptr);
        }
        const std::int64_t from = std::max(fs, e->start), to = std::min(fe, e->end);
        run_voice(v, from, to, dry_.data() + 2 * (from - fs), send + (from - fs));
        if (e->end > fe) next.push_back(v);
    }
    active_ = std::move(next);
    if (!send_.empty()) {
        const std::int64_t ring = static_cast<std::int64_t>(send_.size());
        for (std::int64_t i = 0; i < kSamplesPerFrame; ++i)
            send_[static_cast<std::size_t>((fs + i) % ring)] = send[i];
    }
}

void Renderer::render_frame(Frame k, std::int16_t* out) {
    const Score& score = song_.score;
    if (k != next_) {
        // Seek: forget every voice, refill the echo's memory from the frames before.
        active_.clear();
        std::fill(send_.begin(), send_.end(), 0);
        const std::int64_t memory =
            (echo_delay_ * score.echo_taps + kSamplesPerFrame - 1) / kSamplesPerFrame;
        for (std::int64_t j = std::max<std::int64_t>(0, k - memory); j < k; ++j)
            mix_frame(static_cast<Frame>(j));
    }
    mix_frame(k);
    next_ = k + 1;
    const std::int64_t fs = std::int64_t{k} * kSamplesPerFrame;
    const std::int64_t ring = static_cast<std::int64_t>(send_.size());
    const std::int64_t v0 = volume_.at(k), v1 = volume_.at(k + 1);
    for (std::int64_t i = 0; i < kSamplesPerFrame; ++i) {
        const std::int64_t volume = v0 + (v1 - v0) * i / kSamplesPerFrame;
        std::int64_t left = dry_[static_cast<std::size_t>(2 * i)],
                     right = dry_[static_cast<std::size_t>(2 * i + 1)];
        std::int64_t gain = kQ15;
        for (int t = 1; t <= score.echo_taps && ring > 0; ++t) {
            gain = (gain * score.echo_feedback) >> 15;
            const std::int64_t n = fs + i - t * echo_delay_;
            if (n < 0) break;
            const std::int64_t x = (send_[static_cast<std::size_t>(n % ring)] * gain) >> 15;
            // Ping-pong: odd repeats lean left, even ones right.
            left += (t & 1) ? (x * 3) >> 2 : x >> 2;
            right += (t & 1) ? x >> 2 : (x * 3) >> 2;
        }
        out[2 * i] = limit_sample((left * volume) >> 15);
        out[2 * i + 1] = limit_sample((right * volume) >> 15);
    }
}

} // namespace knot::synth
