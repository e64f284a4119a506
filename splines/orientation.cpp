// Building and sampling orientation tracks (see orientation.hpp). The keys
// are Q14 quaternions; everything between them is computed in Q30 and
// rounded to Q14 once, after a final normalisation.
#include "splines/orientation.hpp"

#include "splines/rotation.hpp"

#include "splines/decimal.hpp"
#include "splines/tangents.hpp"

#include <algorithm>
#include <cmath>

namespace knot {

namespace {

constexpr DecimalScale kDegrees{8192, 45};

std::string degrees_text(std::int64_t raw) {
    return format_decimal(raw, kDegrees) + " degrees";
}

bool in_range(std::int64_t v, std::int64_t limit) {
    return v >= -limit && v <= limit;
}

WideQuat key_wide(const Track& t, std::size_t i) {
    const TrackValue& r = t.resolved[i];
    return widen(Quat{r[0], r[1], r[2], r[3]});
}

// The Q30 log vector rounded to Q14 radians (|component| <= pi * 2^14 =
// 51472), the unit tangents.cpp works in.
std::int64_t q14(std::int64_t wide) {
    return (wide + (std::int64_t{1} << 15)) >> 16;
}

class Builder {
  public:
    explicit Builder(Track& t) : t_(t), n_(static_cast<int>(t.keys.size())) {}

    std::vector<TrackIssue> run() {
        t_.resolved.clear();
        t_.segments.clear();
        t_.arcs.clear();
        if (t_.dims != kOrientationDims || t_.q != kOrientationQ || t_.angle)
            issue(-1, "an orientation track has dims=4 and no Q format or angle",
                  "'orientation' alone (the quaternion w x y z in Q14)");
        for (int i = 0; i < n_; ++i) {
            const KeyProblem p = orientation_key_problem(key(i));
            if (!p.message.empty()) issue(i, p.message, p.expected);
            if (!orientation_interp(key(i).interp))
                issue(i,
                      std::string("interpolation '") + interp_name(key(i).interp) +
                          "' on an orientation track",
                      orientation_interp_list());
        }
        if (!issues_.empty()) return issues_;
        resolve();
        closed_ = t_.after == Extrapolation::loop && n_ >= 3 && same_rotation(0, n_ - 1);
        logs_.resize(static_cast<std::size_t>(std::max(0, n_ - 1)));
        for (int i = 0; i + 1 < n_; ++i)
            logs_[static_cast<std::size_t>(i)] = quat_log(conjugate(wide(i)) * wide(i + 1));
        for (int i = 0; i + 1 < n_; ++i)
            t_.arcs.push_back(segment(i));
        t_.segments.resize(t_.arcs.size()); // unused, kept parallel to the keys
        return issues_;
    }

  private:
    const Key& key(int i) const { return t_.keys[static_cast<std::size_t>(i)]; }
    WideQuat wide(int i) const { return key_wide(t_, static_cast<std::size_t>(i)); }
    std::int64_t length(int i) const { return std::int64_t{key(i + 1).frame} - key(i).frame; }
    const WideVec& log(int segment) const { return logs_[static_cast<std::size_t>(segment)]; }

    void issue(int k, std::string message, std::string expected) {
        TrackIssue is{std::move(message), std::move(expected), k, 0, 0};
        if (k >= 0) is.line = key(k).line, is.column = key(k).column;
        issues_.push_back(std::move(is));
    }

    // Normalised once, rounded to Q14, then each key turned to the hemisphere
    // of the previous one (or away from it after a `long` key), so that every
    // segment takes the way asked for.
    void resolve() {
        t_.resolved.assign(static_cast<std::size_t>(n_), TrackValue{});
        for (int i = 0; i < n_; ++i) {
            Quat q = key(i).form == KeyForm::axis_angle
                         ? narrow(key_quaternion(key(i)))
                         : euler_key_quat(key(i).value[0], key(i).value[1], key(i).value[2]);
            if (i > 0) {
                const TrackValue& p = t_.resolved[static_cast<std::size_t>(i - 1)];
                const std::int64_t d = std::int64_t{p[0]} * q.w + std::int64_t{p[1]} * q.x +
                                       std::int64_t{p[2]} * q.y + std::int64_t{p[3]} * q.z;
                if (key(i - 1).long_way ? d > 0 : d < 0) q = {-q.w, -q.x, -q.y, -q.z};
            }
            TrackValue& r = t_.resolved[static_cast<std::size_t>(i)];
            r[0] = q.w, r[1] = q.x, r[2] = q.y, r[3] = q.z;
        }
    }

    bool same_rotation(int a, int b) const {
        const TrackValue &p = t_.resolved[static_cast<std::size_t>(a)],
                         &q = t_.resolved[static_cast<std::size_t>(b)];
        bool same = true, opposite = true;
        for (std::size_t d = 0; d < kOrientationDims; ++d)
            same = same && p[d] == q[d], opposite = opposite && p[d] == -q[d];
        return same || opposite;
    }

    // Tangents at key i in log space, one component at a time: the deltas
    // are the logs of the neighbouring segments (body-frame rotation vectors
    // at key i), so the scalar Catmull-Rom / TCB rules apply unchanged, and
    // scale for uneven spacing the same way.
    struct LogTangents {
        WideVec in, out; // Q14 radians, per whole previous / next segment
    };
    LogTangents tangents(int i, Interp kind) const {
        int prev = -1, next = -1;
        if (i > 0)
            prev = i - 1;
        else if (closed_)
            prev = n_ - 2;
        if (i + 1 < n_)
            next = i;
        else if (closed_)
            next = 0;
        LogTangents lt;
        std::int64_t* in[3] = {&lt.in.x, &lt.in.y, &lt.in.z};
        std::int64_t* out[3] = {&lt.out.x, &lt.out.y, &lt.out.z};
        for (int c = 0; c < 3; ++c) {
            const auto comp = [c](const WideVec& v) { return c == 0 ? v.x : c == 1 ? v.y : v.z; };
            TangentInput ti;
            if (prev >= 0)
                ti.has_prev = true, ti.prev_delta = q14(comp(log(prev))),
                ti.prev_length = length(prev);
            if (next >= 0)
                ti.has_next = true, ti.next_delta = q14(comp(log(next))),
                ti.next_length = length(next);
            const KeyTangents kt = interp_info(kind).tangents == TangentRule::tcb
                                       ? tcb_tangents(ti, key(i).tcb)
                                       : catmull_rom_tangents(ti);
            *in[c] = kt.in, *out[c] = kt.out;
        }
        return lt;
    }

    SquadSegment segment(int i) const {
        SquadSegment s;
        const WideQuat q0 = wide(i), q1 = wide(i + 1);
        s.keys = make_arc(q0, q1);
        const Interp kind = key(i).interp;
        if (!squad_kind(kind)) return s;
        // squad'(0) = q0 (L + 2 log(q0^-1 a)) and squad'(1) = q1 (L - 2 log(q1^-1 b))
        // for L = log(q0^-1 q1): a and b that give the tangents V_out, V_in are
        // a = q0 exp((V_out - L) / 2), b = q1 exp((L - V_in) / 2).
        const WideVec l = log(i);
        const WideVec v_out = tangents(i, kind).out, v_in = tangents(i + 1, kind).in;
        const auto half = [](std::int64_t tangent_q14, std::int64_t minus) {
            return (tangent_q14 * 65536 - minus) / 2;
        };
        const WideQuat a =
            q0 * quat_exp({half(v_out.x, l.x), half(v_out.y, l.y), half(v_out.z, l.z)});
        const WideQuat b =
            q1 * quat_exp({-half(v_in.x, l.x), -half(v_in.y, l.y), -half(v_in.z, l.z)});
        s.inner = make_arc(a, b);
        s.squad = true;
        return s;
    }

    Track& t_;
    int n_;
    bool closed_ = false;
    std::vector<WideVec> logs_;
    std::vector<TrackIssue> issues_;
};

// True where the track shows a key itself: at the key, held after it, or after the last.
bool on_key(const Track& t, const Location& at) {
    const Key& k = t.keys[at.key];
    return at.key + 1 == t.keys.size() || k.interp == Interp::step || at.frame == k.frame;
}

// The orientation at a located frame, unit Q30; key frames give the key.
WideQuat wide_at(const Track& t, const Location& at, EvalMode mode) {
    const std::size_t i = at.key;
    const Key& k = t.keys[i];
    if (on_key(t, at)) return normalize(key_wide(t, i));
    const SquadSegment& s = t.arcs[i];
    const std::int64_t num = at.frame - k.frame, den = std::int64_t{t.keys[i + 1].frame} - k.frame;
    const WideQuat p = arc_at(s.keys, num, den);
    if (mode == EvalMode::linear || !s.squad) return normalize(p);
    const WideQuat inner = arc_at(s.inner, num, den);
    // h = 2u(1 - u) in Q30, u = num / den.
    const std::int64_t u = div_round(num * kWideOne, den);
    const std::int64_t h = (2 * u * (kWideOne - u) + (kWideOne >> 1)) >> kWideShift;
    return normalize(arc_at(make_arc(p, inner), h, kWideOne));
}

bool sampleable(const Track& t) {
    return t.built && t.orientation && !t.keys.empty() && t.resolved.size() == t.keys.size() &&
           t.arcs.size() + 1 == t.keys.size();
}

} // namespace

Track make_orientation_track(std::string name) {
    Track t;
    t.name = std::move(name);
    t.orientation = true;
    t.dims = kOrientationDims;
    t.q = kOrientationQ;
    return t;
}

Key make_euler_key(Frame frame, std::int32_t yaw, std::int32_t pitch, std::int32_t roll,
                   Interp interp) {
    Key k;
    k.frame = frame;
    k.form = KeyForm::euler;
    k.value[0] = yaw, k.value[1] = pitch, k.value[2] = roll;
    k.interp = interp;
    return k;
}

int orientation_numbers(KeyForm form) {
    return form == KeyForm::axis_angle ? 4 : 3;
}

KeyProblem orientation_key_problem(const Key& k) {
    const std::string angle_range = "-360 .. 360 degrees";
    if (k.form == KeyForm::euler) {
        for (int d = 0; d < 3; ++d)
            if (!in_range(k.value[static_cast<std::size_t>(d)], kOrientationAngleLimit))
                return {d,
                        "angle " + degrees_text(k.value[static_cast<std::size_t>(d)]) +
                            " out of range",
                        angle_range};
        return {};
    }
    if (k.form != KeyForm::axis_angle)
        return {-1, "orientation key without an orientation",
                "yaw pitch roll, or axis X Y Z ANGLE"};
    for (int d = 0; d < 3; ++d)
        if (!in_range(k.value[static_cast<std::size_t>(d)], kAxisLimit))
            return {d,
                    "axis component " +
                        format_decimal(k.value[static_cast<std::size_t>(d)], {kAxisOne, 1}) +
                        " out of range",
                    "-1000 .. 1000"};
    if (k.value[0] == 0 && k.value[1] == 0 && k.value[2] == 0)
        return {0, "zero axis", "an axis with a non-zero component"};
    if (!in_range(k.value[3], kOrientationAngleLimit))
        return {3, "angle " + degrees_text(k.value[3]) + " out of range", angle_range};
    return {};
}

WideQuat key_quaternion(const Key& k) {
    if (k.form == KeyForm::axis_angle)
        return quat_from_axis_angle(k.value[0], k.value[1], k.value[2], k.value[3]);
    return quat_from_euler(k.value[0], k.value[1], k.value[2]);
}

bool orientation_interp(Interp interp) {
    const InterpInfo& k = interp_info(interp);
    return k.shape == SegmentShape::hold || k.shape == SegmentShape::line || squad_kind(interp);
}

bool squad_kind(Interp interp) {
    const TangentRule r = interp_info(interp).tangents;
    return r == TangentRule::catmull_rom || r == TangentRule::tcb;
}

std::string orientation_interp_list() {
    std::vector<const char*> names;
    for (const InterpInfo& k : kInterps)
        if (orientation_interp(k.kind)) names.push_back(k.name);
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i)
        s += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return s;
}

std::vector<TrackIssue> build_orientation(Track& track) {
    return Builder(track).run();
}

void sample_orientation(const Track& t, const Location& at, EvalMode mode, std::int32_t* out) {
    // A key's own Q14 quaternion as built (normalising it again could move it
    // by an LSB, and Euler keys are chosen to match the engine's Euler matrix).
    if (sampleable(t) && on_key(t, at)) {
        const TrackValue& r = t.resolved[at.key];
        out[0] = r[0], out[1] = r[1], out[2] = r[2], out[3] = r[3];
        return;
    }
    const Quat q = sampleable(t) ? narrow(wide_at(t, at, mode)) : Quat{};
    out[0] = q.w, out[1] = q.x, out[2] = q.y, out[3] = q.z;
}

WideQuat sample_orientation_wide(const Track& t, Frame frame, EvalMode mode) {
    if (!sampleable(t)) return {};
    return wide_at(t, locate(t, frame), mode);
}

std::array<double, 3> angular_velocity(const Track& t, Frame frame, EvalMode mode) {
    const WideQuat a = sample_orientation_wide(t, frame, mode);
    const WideQuat b = sample_orientation_wide(t, frame < kFrameLimit ? frame + 1 : frame, mode);
    WideQuat r = conjugate(a) * b;
    if (r.w < 0) r = negate(r); // the same turn, the short way (a loop's seam flips the sign)
    const double x = static_cast<double>(r.x), y = static_cast<double>(r.y),
                 z = static_cast<double>(r.z);
    const double v = std::hypot(x, y, z);
    if (v == 0) return {0, 0, 0};
    const double k =
        2.0 * std::atan2(v, static_cast<double>(r.w)) * 180.0 / 3.14159265358979323846 / v;
    return {x * k, y * k, z * k};
}

} // namespace knot
