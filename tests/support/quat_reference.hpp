// A double-precision quaternion reference for the orientation tests, written
// independently of splines/quat.*: Hamilton product, log and exp, slerp by
// the sine-weight formula (as glm::mix), squad as in lib3ds/glm, and
// Catmull-Rom / Kochanek-Bartels tangents in log space, as lib3ds computes
// them (float_key_setup: the continuity blend of the uneven-spacing factors).
#pragma once

#include <array>
#include <cmath>
#include <vector>

namespace knot::ref {

struct Q {
    double w = 1, x = 0, y = 0, z = 0;
};
struct V {
    double x = 0, y = 0, z = 0;
};

inline constexpr double kPi = 3.14159265358979323846;

inline Q mul(const Q& a, const Q& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Q conj(const Q& q) {
    return {q.w, -q.x, -q.y, -q.z};
}
inline double dot(const Q& a, const Q& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double norm(const Q& q) {
    return std::sqrt(dot(q, q));
}
inline Q unit(const Q& q) {
    const double n = norm(q);
    return {q.w / n, q.x / n, q.y / n, q.z / n};
}
inline V scale(const V& v, double k) {
    return {v.x * k, v.y * k, v.z * k};
}
inline V add(const V& a, const V& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V sub(const V& a, const V& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline double length(const V& v) {
    return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

inline V log(const Q& q) {
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    if (n == 0) return {};
    const double a = std::atan2(n, q.w);
    return {q.x * a / n, q.y * a / n, q.z * a / n};
}
inline Q exp(const V& v) {
    const double t = length(v);
    if (t == 0) return {};
    const double s = std::sin(t) / t;
    return {std::cos(t), v.x * s, v.y * s, v.z * s};
}

// The sine-weight slerp, no hemisphere flip (the keys are already flipped).
inline Q slerp(const Q& a, const Q& b, double u) {
    const double d = std::fmax(-1.0, std::fmin(1.0, dot(a, b)));
    const double om = std::acos(d);
    const double s = std::sin(om);
    if (s < 1e-12) return a;
    const double ka = std::sin((1 - u) * om) / s, kb = std::sin(u * om) / s;
    return {ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z};
}

inline Q squad(const Q& q0, const Q& q1, const Q& a, const Q& b, double u) {
    return slerp(slerp(q0, q1, u), slerp(a, b, u), 2 * u * (1 - u));
}

// The rotation angle between two orientations, in degrees (q and -q alike).
inline double angle_deg(const Q& a, const Q& b) {
    const Q r = mul(conj(unit(a)), unit(b));
    const double n = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    return 2 * std::atan2(n, std::fabs(r.w)) * 180 / kPi;
}

// Kochanek-Bartels parameters as reals in -1..1.
struct Tcb {
    double t = 0, c = 0, b = 0;
};

struct Keys {
    std::vector<double> frames;
    std::vector<Q> q; // unit, already in each other's hemisphere
    std::vector<Tcb> tcb;
    bool use_tcb = false;
    bool closed = false;
};

// Inner control points of segment i: a (leaving key i) and b (arriving at
// key i+1), from log-space tangents V: a = q_i exp((V_out - L)/2),
// b = q_{i+1} exp((L - V_in)/2), L = log(q_i^-1 q_{i+1}).
inline std::array<Q, 2> controls(const Keys& k, int i) {
    const int n = static_cast<int>(k.q.size());
    const auto seg_log = [&](int s) { return log(mul(conj(k.q[s]), k.q[s + 1])); };
    const auto len = [&](int s) { return k.frames[s + 1] - k.frames[s]; };
    // out tangent at key j (in units of segment j) or in tangent (units of segment j-1).
    const auto tangent = [&](int j, bool out) {
        int prev = j - 1, next = j;
        if (j == 0) prev = k.closed ? n - 2 : -1;
        if (j == n - 1) next = k.closed ? 0 : -1;
        const Tcb p = k.use_tcb ? k.tcb[j] : Tcb{};
        if (prev < 0 ||
            next < 0) { // the chord, (1-T)(1+CB) leaving the first key, (1-T)(1-CB) into the last
            const V chord = prev < 0 ? seg_log(next) : seg_log(prev);
            return scale(chord, (1 - p.t) * (prev < 0 ? 1 + p.c * p.b : 1 - p.c * p.b));
        }
        const V dp = seg_log(prev), dn = seg_log(next);
        const double lp = len(prev), ln = len(next);
        const double c = std::fabs(p.c);
        const double f = 2 * (out ? ln : lp) / (lp + ln);
        const double blend = f + c - c * f;
        const double wp = out ? (1 + p.c) * (1 + p.b) : (1 - p.c) * (1 + p.b);
        const double wn = out ? (1 - p.c) * (1 - p.b) : (1 + p.c) * (1 - p.b);
        return scale(add(scale(dp, wp), scale(dn, wn)), (1 - p.t) / 2 * blend);
    };
    const V l = seg_log(i);
    const Q a = mul(k.q[i], exp(scale(sub(tangent(i, true), l), 0.5)));
    const Q b = mul(k.q[i + 1], exp(scale(sub(l, tangent(i + 1, false)), 0.5)));
    return {a, b};
}

} // namespace knot::ref
