// Tracks: validation, "shortest" angle unwrapping, automatic tangents and the
// per-segment basis, all computed once in build; sampling is a binary search
// plus one precise segment evaluation.
#include "splines/track.hpp"

#include "splines/decimal.hpp"
#include "splines/orientation.hpp"
#include "splines/rounding.hpp"
#include "splines/tangents.hpp"

#include <algorithm>
#include <cmath>

namespace knot {

namespace {

bool fits_int16(std::int64_t v) {
    return v >= kValueMin && v <= kValueMax;
}

// Raw values in a track's own units, for messages.
std::string real_text(const Track& t, std::int64_t raw) {
    if (t.angle) return format_decimal(raw, {8192, 45}) + " degrees";
    return format_decimal(raw, {std::int64_t{1} << std::clamp(t.q, 0, 15), 1});
}

std::string range_text(const Track& t, std::int64_t lo, std::int64_t hi) {
    if (!t.angle) return real_text(t, lo) + " .. " + real_text(t, hi);
    return format_decimal(lo, {8192, 45}) + " .. " + format_decimal(hi, {8192, 45}) + " degrees";
}

std::string int16_range_text(const Track& t) {
    return range_text(t, kValueMin, kValueMax);
}

class Builder {
  public:
    explicit Builder(Track& t) : t_(t), n_(static_cast<int>(t.keys.size())) {}

    std::vector<TrackIssue> run() {
        t_.built = false;
        t_.resolved.clear();
        t_.segments.clear();
        if (t_.orientation) { // its own builder (orientation.cpp) after the common checks
            if (check_header() && check_keys()) issues_ = build_orientation(t_);
            t_.built = issues_.empty();
            return issues_;
        }
        if (!check_header() || !check_keys() || !resolve() || !check_spans()) return issues_;
        cyclic_ = closed_loop();
        for (int i = 0; i + 1 < n_; ++i)
            build_segment(i);
        if (issues_.empty())
            t_.built = true;
        else
            t_.segments.clear();
        return issues_;
    }

  private:
    void issue(int key, std::string message, std::string expected) {
        TrackIssue is{std::move(message), std::move(expected), key, 0, 0};
        if (key >= 0 && key < n_)
            is.line = t_.keys[static_cast<std::size_t>(key)].line,
            is.column = t_.keys[static_cast<std::size_t>(key)].column;
        issues_.push_back(std::move(is));
    }

    const Key& key(int i) const { return t_.keys[static_cast<std::size_t>(i)]; }
    std::int64_t r(int i, int d) const {
        return t_.resolved[static_cast<std::size_t>(i)][static_cast<std::size_t>(d)];
    }
    std::int64_t length(int i) const { return std::int64_t{key(i + 1).frame} - key(i).frame; }

    bool check_header() {
        if (t_.dims < 1 || t_.dims > kMaxDims)
            issue(-1, "track has " + std::to_string(t_.dims) + " dimensions",
                  "1 .. " + std::to_string(kMaxDims));
        if (t_.q < 0 || t_.q > 15)
            issue(-1, "Q format " + std::to_string(t_.q) + " is not supported", "q=0 .. q=15");
        if (t_.angle && t_.q != 0) issue(-1, "an angle track has no Q format", "q=0 with angle");
        if (t_.shortest && !t_.angle)
            issue(-1, "shortest applies to angle tracks only", "angle together with shortest");
        if (!rocket_kind_allowed(t_.rocket))
            issue(-1, std::string("rocket=") + interp_name(t_.rocket) + " is not a Rocket kind",
                  "rocket=linear, catmull-rom, auto-clamped or tcb");
        if (t_.keys.empty()) issue(-1, "track has no keys", "at least one key");
        if (n_ > kMaxKeysPerTrack)
            issue(-1, "track has " + std::to_string(n_) + " keys",
                  "at most " + std::to_string(kMaxKeysPerTrack));
        return issues_.empty();
    }

    bool check_keys() {
        for (int i = 0; i < n_; ++i) {
            const Key& k = key(i);
            if (k.frame < -kFrameLimit || k.frame > kFrameLimit)
                issue(i, "key frame " + std::to_string(k.frame) + " out of range",
                      "a frame within -" + std::to_string(kFrameLimit) + " .. " +
                          std::to_string(kFrameLimit));
            else if (i > 0 && k.frame <= key(i - 1).frame)
                issue(i, "key frame " + std::to_string(k.frame) + " is not after the previous key",
                      "a frame greater than " + std::to_string(key(i - 1).frame));
            if (static_cast<int>(k.interp) >= kInterpCount)
                issue(i, "unknown interpolation", "one of the Interp values");
            for (int d = 0; d < t_.dims && d < kMaxDims && !t_.orientation; ++d) {
                const std::int64_t v = k.value[static_cast<std::size_t>(d)];
                if (t_.angle ? (v < -kAngleLimit || v > kAngleLimit) : !fits_int16(v))
                    issue(i,
                          "value " + real_text(t_, v) + " out of range in dimension " +
                              std::to_string(d + 1),
                          t_.angle ? range_text(t_, -kAngleLimit, kAngleLimit)
                                   : int16_range_text(t_));
                const KeyNumbers numbers = interp_info(k.interp).numbers;
                if (numbers != KeyNumbers::none)
                    for (const TrackValue* g : {&k.tangent_out, &k.tangent_in})
                        if (!fits_int16((*g)[static_cast<std::size_t>(d)]))
                            issue(i,
                                  std::string(numbers == KeyNumbers::tangents ? "tangent "
                                                                              : "handle ") +
                                      real_text(t_, (*g)[static_cast<std::size_t>(d)]) +
                                      " out of the 16-bit range",
                                  int16_range_text(t_));
            }
            for (std::int32_t p : {k.tcb.tension, k.tcb.continuity, k.tcb.bias})
                if (p < -kTcbOne || p > kTcbOne)
                    issue(i, "tcb parameter " + format_decimal(p, {kTcbOne, 1}) + " out of range",
                          "-1 .. 1");
        }
        return issues_.empty();
    }

    // "shortest": each angle key becomes the equivalent (mod one turn) nearest
    // to the previous resolved key; a half turn resolves to -180 degrees.
    bool resolve() {
        t_.resolved.resize(static_cast<std::size_t>(n_));
        for (int i = 0; i < n_; ++i)
            for (int d = 0; d < t_.dims; ++d) {
                std::int64_t v = key(i).value[static_cast<std::size_t>(d)];
                if (t_.shortest && i > 0) {
                    const std::int64_t prev = r(i - 1, d);
                    const std::int64_t delta =
                        ((v - prev) % kAngleTurn + kAngleTurn + kAngleTurn / 2) % kAngleTurn -
                        kAngleTurn / 2;
                    v = prev + delta;
                    if (v < -kAngleLimit || v > kAngleLimit) {
                        issue(i, "shortest path takes the angle to " + real_text(t_, v),
                              "unwrapped angles within " +
                                  range_text(t_, -kAngleLimit, kAngleLimit));
                        return false;
                    }
                }
                t_.resolved[static_cast<std::size_t>(i)][static_cast<std::size_t>(d)] =
                    static_cast<std::int32_t>(v);
            }
        return true;
    }

    // Angle segments are relative to their first key, so their span must be a
    // 16-bit value (whatever the kind: the neighbours' tangents use it too).
    bool check_spans() {
        if (!t_.angle) return true;
        for (int i = 0; i + 1 < n_; ++i)
            for (int d = 0; d < t_.dims; ++d) {
                const std::int64_t span = r(i + 1, d) - r(i, d);
                if (!fits_int16(span))
                    issue(i,
                          "angle segment to the next key spans " + real_text(t_, span) +
                              " in dimension " + std::to_string(d + 1),
                          "a span within " + int16_range_text(t_) + "; add a key in between");
            }
        return issues_.empty();
    }

    // A loop whose last key repeats the first (plain: the same value; angle:
    // the same angle, whole turns apart) is closed: automatic tangents at both
    // ends then see the keys across the seam, so the loop is C1 there too.
    bool closed_loop() const {
        if (t_.after != Extrapolation::loop || n_ < 3) return false;
        for (int d = 0; d < t_.dims; ++d) {
            const std::int64_t w = r(n_ - 1, d) - r(0, d);
            if (t_.angle ? w % kAngleTurn != 0 : w != 0) return false;
        }
        return true;
    }

    TangentInput neighbours(int i, int d) const {
        TangentInput in;
        if (i > 0) {
            in.has_prev = true, in.prev_delta = r(i, d) - r(i - 1, d),
            in.prev_length = length(i - 1);
        } else if (cyclic_) {
            in.has_prev = true, in.prev_delta = r(n_ - 1, d) - r(n_ - 2, d),
            in.prev_length = length(n_ - 2);
        }
        if (i + 1 < n_) {
            in.has_next = true, in.next_delta = r(i + 1, d) - r(i, d), in.next_length = length(i);
        } else if (cyclic_) {
            in.has_next = true, in.next_delta = r(1, d) - r(0, d), in.next_length = length(0);
        }
        return in;
    }

    KeyTangents automatic_tangents(TangentRule rule, int i, int d) const {
        const TangentInput in = neighbours(i, d);
        switch (rule) {
        case TangentRule::tcb:
            return tcb_tangents(in, key(i).tcb);
        case TangentRule::auto_clamped:
            return auto_clamped_tangents(in);
        default:
            return catmull_rom_tangents(in);
        }
    }

    // The segment leaving key i, as its kind's row in the table says.
    void build_segment(int i) {
        const Key& k = key(i);
        const InterpInfo& info = interp_info(k.interp);
        Segment seg;
        seg.dims = t_.dims;
        try {
            switch (info.shape) {
            case SegmentShape::hold:
            case SegmentShape::line:
                break; // evaluated directly from the keys, no basis needed
            case SegmentShape::ramp:
                seg = ramp_segment(i);
                break;
            case SegmentShape::hermite:
            case SegmentShape::bezier: {
                Controls rows{};
                if (controls(i, info, rows)) // else reported there
                    seg = make_segment(info.shape == SegmentShape::bezier ? SegmentKind::bezier
                                                                          : SegmentKind::hermite,
                                       t_.dims, rows);
                break;
            }
            }
        } catch (const SegmentRangeError& e) {
            issue(i,
                  std::string("segment to the next key overshoots the 16-bit range in dimension ") +
                      std::to_string(e.dim + 1) + ": " +
                      (t_.angle ? "its span reaches " : "reaches ") + real_text(t_, e.worst),
                  "a curve within " + int16_range_text(t_) +
                      "; move the keys closer or use gentler tangents");
        }
        t_.segments.push_back(seg);
    }

    // Segment values: absolute for plain tracks, relative to key i for angles.
    std::int64_t seg_p0(int i, int d) const { return t_.angle ? 0 : r(i, d); }
    std::int64_t seg_p1(int i, int d) const {
        return t_.angle ? r(i + 1, d) - r(i, d) : r(i + 1, d);
    }

    // Both ends fit int16 (plain values; angle spans, checked before).
    Segment ramp_segment(int i) const {
        Row p0{}, p1{};
        for (int d = 0; d < t_.dims; ++d) {
            const auto du = static_cast<std::size_t>(d);
            p0[du] = static_cast<Value>(seg_p0(i, d));
            p1[du] = static_cast<Value>(seg_p1(i, d));
        }
        return make_ramp_segment(t_.dims, p0, p1);
    }

    // Hermite rows p0 p1 g0 g1 or Bezier rows P0..P3; false (reported) when
    // one does not fit int16.
    bool controls(int i, const InterpInfo& info, Controls& rows) {
        const Key& k = key(i);
        const bool bezier = info.shape == SegmentShape::bezier;
        for (int d = 0; d < t_.dims; ++d) {
            const auto du = static_cast<std::size_t>(d);
            const std::int64_t p0 = seg_p0(i, d), p1 = seg_p1(i, d);
            std::int64_t g0 = 0, g1 = 0;
            const char* what = "tangent";
            if (info.tangents == TangentRule::given) {
                g0 = k.tangent_out[du], g1 = k.tangent_in[du];
            } else if (automatic(info.tangents)) {
                g0 = automatic_tangents(info.tangents, i, d).out;
                g1 = automatic_tangents(info.tangents, i + 1, d).in;
                what = "automatic tangent";
            }
            std::int64_t rows64[4] = {p0, p1, g0, g1};
            if (bezier) {
                rows64[1] = p0 + g0, rows64[2] = p1 + g1, rows64[3] = p1;
                what = t_.angle ? "handle (relative to the segment start)" : "handle";
            }
            for (int row = 0; row < 4; ++row) {
                if (!fits_int16(rows64[row])) {
                    issue(i,
                          std::string(what) + " " + real_text(t_, rows64[row]) +
                              " out of the 16-bit range in dimension " + std::to_string(d + 1),
                          "a value within " + int16_range_text(t_) +
                              "; move the keys closer or use gentler tangents");
                    return false;
                }
                rows[static_cast<std::size_t>(row)][du] = static_cast<Value>(rows64[row]);
            }
        }
        return true;
    }

    Track& t_;
    int n_;
    bool cyclic_ = false;
    std::vector<TrackIssue> issues_;
};

std::string error_text(const std::string& track, const TrackIssue& is) {
    std::string s = "track '" + track + "'";
    if (is.key >= 0) s += " key " + std::to_string(is.key);
    if (is.line > 0) s += " (line " + std::to_string(is.line) + ")";
    return s + ": " + is.message + " (expected " + is.expected + ")";
}

} // namespace

TrackError::TrackError(const std::string& track, const TrackIssue& is)
    : std::runtime_error(error_text(track, is)), issue(is) {}

std::vector<TrackIssue> try_build_track(Track& track) {
    return Builder(track).run();
}

void build_track(Track& track) {
    const std::vector<TrackIssue> issues = try_build_track(track);
    if (!issues.empty()) throw TrackError(track.name, issues.front());
}

Location locate(const Track& t, Frame frame) {
    const std::int64_t first = t.keys.front().frame, last = t.keys.back().frame;
    std::int64_t f = frame;
    const std::int64_t period = last - first;
    if ((f < first && t.before == Extrapolation::loop) ||
        (f > last && t.after == Extrapolation::loop)) {
        if (period > 0) f = first + ((f - first) % period + period) % period;
    }
    const bool outside = f < first || f > last;
    f = std::clamp(f, first, last); // hold
    // The last key whose frame is <= f: a binary search.
    const auto it = std::upper_bound(t.keys.begin(), t.keys.end(), f,
                                     [](std::int64_t v, const Key& k) { return v < k.frame; });
    return {static_cast<std::size_t>(it - t.keys.begin()) - 1, f, outside};
}

namespace {

bool sampleable(const Track& t) {
    return t.built && !t.keys.empty() && t.resolved.size() == t.keys.size();
}

// Everything of sample() but a curve's evaluation: either writes the value
// and returns false, or returns true with the segment and its t in `at`.
bool value_or_curve(const Track& t, Frame frame, EvalMode mode, std::int32_t* out, SegmentAt& at) {
    const int dims = std::clamp(t.dims, 1, kMaxDims);
    if (!sampleable(t)) {
        std::fill(out, out + dims, 0);
        return false;
    }
    const std::size_t n = t.keys.size();
    const Location where = locate(t, frame);
    const std::size_t i = where.key;
    const std::int64_t f = where.frame;
    if (t.orientation) {
        sample_orientation(t, where, mode, out);
        return false;
    }
    const TrackValue& p0 = t.resolved[i];
    const SegmentShape shape = interp_info(t.keys[i].interp).shape;
    if (i + 1 == n || shape == SegmentShape::hold) {
        std::copy(p0.begin(), p0.begin() + dims, out);
        return false;
    }
    const TrackValue& p1 = t.resolved[i + 1];
    const std::int64_t along = f - t.keys[i].frame;                 // 0 .. len - 1
    const std::int64_t len = t.keys[i + 1].frame - t.keys[i].frame; // 1 .. 2^26
    if (mode == EvalMode::linear || shape == SegmentShape::line) {
        // The straight line itself, rounded once (halves up):
        // p0 + floor(span along / len + 1/2). |2 span along| < 2^17 2^26.
        for (int d = 0; d < dims; ++d) {
            const auto du = static_cast<std::size_t>(d);
            const std::int64_t span = std::int64_t{p1[du]} - p0[du];
            out[d] = static_cast<std::int32_t>(p0[du] + floor_div(2 * span * along + len, 2 * len));
        }
        return false;
    }
    // t = round(2^15 along / len), halves up: at most 1/65536 from the true tau.
    at = {&t.segments[i], static_cast<Param>(((along << (kParamShift + 1)) + len) / (2 * len))};
    return true;
}

// A curve's value from its segment's: angle segments are relative to their
// first key.
void curve_value(const Track& t, const SegmentAt& at, const Value* v, std::int32_t* out) {
    const int dims = std::clamp(t.dims, 1, kMaxDims);
    const TrackValue& p0 = t.resolved[static_cast<std::size_t>(at.segment - t.segments.data())];
    for (int d = 0; d < dims; ++d)
        out[d] = (t.angle ? p0[static_cast<std::size_t>(d)] : 0) + std::int32_t{v[d]};
}

} // namespace

void sample(const Track& t, Frame frame, EvalMode mode, std::int32_t* out) {
    SegmentAt at;
    if (!value_or_curve(t, frame, mode, out, at)) return;
    Value v[kMaxDims];
    eval_precise(*at.segment, at.t, v);
    curve_value(t, at, v, out);
}

TrackValue sample(const Track& track, Frame frame, EvalMode mode) {
    TrackValue v{};
    sample(track, frame, mode, v.data());
    return v;
}

void sample_frames(const Track& t, Frame first, std::size_t count, EvalMode mode, TrackValue* out) {
    const int dims = std::clamp(t.dims, 1, kMaxDims);
    SegmentAt at[kSampleBatch];
    std::size_t slot[kSampleBatch];
    Value v[kSampleBatch * kMaxDims];
    for (std::size_t base = 0; base < count; base += kSampleBatch) {
        const std::size_t m = std::min(kSampleBatch, count - base);
        std::size_t curves = 0;
        for (std::size_t k = base; k < base + m; ++k) {
            out[k] = TrackValue{};
            const auto frame = static_cast<Frame>(first + static_cast<std::int64_t>(k));
            if (value_or_curve(t, frame, mode, out[k].data(), at[curves])) slot[curves++] = k;
        }
        eval_precise_batch(at, curves, dims, v);
        for (std::size_t j = 0; j < curves; ++j)
            curve_value(t, at[j], &v[j * static_cast<std::size_t>(dims)], out[slot[j]].data());
    }
}

void sample_derivative(const Track& t, Frame frame, EvalMode mode, double* out) {
    const int dims = std::clamp(t.dims, 1, kMaxDims);
    std::fill(out, out + dims, 0.0);
    if (!sampleable(t)) return;
    const Location at = locate(t, frame);
    const std::size_t i = at.key;
    const SegmentShape shape = interp_info(t.keys[i].interp).shape;
    if (at.outside || i + 1 == t.keys.size() || shape == SegmentShape::hold || t.orientation)
        return;
    const auto length = static_cast<double>(t.keys[i + 1].frame - t.keys[i].frame);
    const double tau = static_cast<double>(at.frame - t.keys[i].frame) / length;
    for (int d = 0; d < dims; ++d) {
        const auto du = static_cast<std::size_t>(d);
        if (mode == EvalMode::linear || shape == SegmentShape::line) {
            out[d] = (static_cast<double>(t.resolved[i + 1][du]) - t.resolved[i][du]) / length;
        } else {
            const auto& b = t.segments[i].basis;
            out[d] = ((3.0 * b[0][du] * tau + 2.0 * b[1][du]) * tau + b[2][du]) / length;
        }
    }
}

double to_real(const Track& track, std::int32_t raw) {
    if (track.angle) return static_cast<double>(raw) / kAngleTurn;
    return std::ldexp(static_cast<double>(raw), -std::clamp(track.q, 0, 15));
}

bool same_definition(const Track& a, const Track& b) {
    if (a.name != b.name || a.dims != b.dims || a.q != b.q || a.angle != b.angle ||
        a.shortest != b.shortest || a.orientation != b.orientation || a.before != b.before ||
        a.after != b.after || a.default_interp != b.default_interp || a.rocket != b.rocket ||
        a.keys.size() != b.keys.size())
        return false;
    const auto dims = static_cast<std::size_t>(std::clamp(a.dims, 1, kMaxDims));
    const auto same_prefix = [dims](const TrackValue& x, const TrackValue& y) {
        return std::equal(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(dims), y.begin());
    };
    for (std::size_t i = 0; i < a.keys.size(); ++i) {
        const Key &x = a.keys[i], &y = b.keys[i];
        if (x.frame != y.frame || x.interp != y.interp || !same_prefix(x.value, y.value) ||
            !(x.tcb == y.tcb) || x.form != y.form || x.long_way != y.long_way)
            return false;
        if (interp_info(x.interp).numbers != KeyNumbers::none &&
            (!same_prefix(x.tangent_out, y.tangent_out) ||
             !same_prefix(x.tangent_in, y.tangent_in)))
            return false;
    }
    return true;
}

bool rocket_kind_allowed(Interp interp) {
    return interp == Interp::linear || automatic(interp_info(interp).tangents);
}

int TrackSet::find(std::string_view name) const {
    for (std::size_t i = 0; i < tracks.size(); ++i)
        if (tracks[i].name == name) return static_cast<int>(i);
    return -1;
}

void sample_all(const TrackSet& set, Frame frame, EvalMode mode, std::vector<TrackValue>& out) {
    out.resize(set.tracks.size());
    for (std::size_t i = 0; i < set.tracks.size(); ++i) {
        out[i] = TrackValue{};
        sample(set.tracks[i], frame, mode, out[i].data());
    }
}

} // namespace knot
