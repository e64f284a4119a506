// `knot plot`: each track over time, the linear and spline paths overlaid,
// keys marked, and under it the velocity, where the linear path's jumps at
// every key show. One panel pair (value, velocity) per dimension.
#include "effects/demo.hpp"
#include "engine/atomic_file.hpp"
#include "engine/png.hpp"
#include "splines/orientation.hpp"
#include "splines/shown_path.hpp"
#include "splines/track.hpp"
#include "tools/commands.hpp"
#include "tools/output_clash.hpp"
#include "tools/parse_args.hpp"
#include "tools/plot_canvas.hpp"
#include "tools/track_source.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace knot::cli {

namespace {

struct PlotArgs {
    std::vector<std::string> names;
    std::string out = "plot.png";
    std::string from, to;
    std::string tracks;
};

constexpr int kPlotW = 960;
constexpr int kPairH = 540;
constexpr int kMaxPairs = 32;

constexpr Pixel kBackground = rgb(14, 14, 22);
constexpr Pixel kPanel = rgb(22, 22, 34);
constexpr Pixel kGrid = rgb(44, 44, 62);
constexpr Pixel kAxis = rgb(150, 150, 170);
constexpr Pixel kText = rgb(220, 220, 232);
constexpr Pixel kKeyLine = rgb(70, 60, 40);
constexpr Pixel kLinear = rgb(255, 140, 40);
constexpr Pixel kSpline = rgb(60, 200, 255);
constexpr Pixel kKey = rgb(255, 255, 255);

struct Box {
    int x, y, w, h;
};

// A tick spacing of 1, 2 or 5 times a power of ten, giving about `target` ticks.
double nice_step(double range, int target) {
    const double raw = range / target;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

std::string tick_label(double v, double step) {
    if (std::fabs(v) < step * 1e-6) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f",
                  step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step))), v);
    return buf;
}

struct Series {
    std::vector<double> linear, spline;
};

class Panel {
  public:
    Panel(Canvas& c, Box box, Frame from, Frame to, double lo, double hi)
        : c_(c), b_(box), from_(from), to_(to), lo_(lo), hi_(hi) {}

    int x_of(Frame f) const {
        const std::int64_t span = std::max<std::int64_t>(1, to_ - from_);
        return b_.x + static_cast<int>((std::int64_t{f - from_} * (b_.w - 1) + span / 2) / span);
    }
    int y_of(double v) const {
        return b_.y + b_.h - 1 -
               static_cast<int>(std::lround((v - lo_) / (hi_ - lo_) * (b_.h - 1)));
    }

    void frame_and_axes(const std::string& y_title) {
        c_.fill_rect(b_.x, b_.y, b_.w, b_.h, kPanel);
        const double ystep = nice_step(hi_ - lo_, 5);
        for (double v = std::ceil(lo_ / ystep) * ystep; v <= hi_ + ystep * 1e-9; v += ystep) {
            const int y = y_of(v);
            c_.fill_rect(b_.x, y, b_.w, 1, kGrid);
            const std::string label = tick_label(v, ystep);
            // A label wider than the margin runs into the panel rather than off the image.
            c_.text(std::max(2, b_.x - 6 - text_width(label)), y - 3, label, kText);
        }
        const double xstep = std::max(1.0, nice_step(std::max(1, to_ - from_), 10));
        for (double f = std::ceil(from_ / xstep) * xstep; f <= to_; f += xstep) {
            const int x = x_of(static_cast<Frame>(f));
            c_.fill_rect(x, b_.y, 1, b_.h, kGrid);
            c_.fill_rect(x, b_.y + b_.h, 1, 4, kAxis);
            const std::string label = tick_label(f, xstep);
            c_.text(x - text_width(label) / 2, b_.y + b_.h + 6, label, kText);
        }
        if (lo_ < 0 && hi_ > 0) c_.fill_rect(b_.x, y_of(0), b_.w, 1, kAxis);
        c_.fill_rect(b_.x - 1, b_.y, 1, b_.h + 1, kAxis);
        c_.fill_rect(b_.x - 1, b_.y + b_.h, b_.w + 1, 1, kAxis);
        c_.text(b_.x + 4, b_.y + 4, y_title, kAxis);
    }

    void key_lines(const std::vector<Frame>& keys) {
        for (Frame k : keys)
            if (k >= from_ && k <= to_) c_.fill_rect(x_of(k), b_.y, 1, b_.h, kKeyLine);
    }

    void curve(const std::vector<double>& v, Pixel color) {
        for (std::size_t i = 0; i + 1 < v.size(); ++i) {
            const Frame f = from_ + static_cast<Frame>(i);
            c_.line(x_of(f), y_of(v[i]), x_of(f + 1), y_of(v[i + 1]), color);
        }
        if (v.size() == 1) c_.set(x_of(from_), y_of(v[0]), color);
    }

    void key_marks(const std::vector<Frame>& keys, const std::vector<double>& values) {
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (keys[i] < from_ || keys[i] > to_) continue;
            const int x = x_of(keys[i]), y = y_of(values[i]);
            c_.rect_outline(x - 3, y - 3, 7, 7, kKey);
        }
    }

  private:
    Canvas& c_;
    Box b_;
    Frame from_, to_;
    double lo_, hi_;
};

void value_range(const Series& s, bool include_zero, double& lo, double& hi) {
    lo = include_zero ? 0 : s.linear.front();
    hi = lo;
    for (const auto* v : {&s.linear, &s.spline})
        for (double x : *v) {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
    if (hi - lo < 1e-9) {
        const double pad = std::max(std::fabs(hi) * 0.1, 1e-3);
        lo -= pad;
        hi += pad;
    } else {
        const double pad = (hi - lo) * 0.06;
        lo -= pad;
        hi += pad;
    }
}

void legend(Canvas& c, int x, int y) {
    const struct {
        const char* label;
        Pixel color;
    } items[] = {{"linear", kLinear}, {"spline", kSpline}};
    for (const auto& it : items) {
        c.fill_rect(x, y + 3, 18, 3, it.color);
        c.text(x + 24, y, it.label, kText);
        x += 24 + text_width(it.label) + 20;
    }
    c.rect_outline(x, y, 7, 7, kKey);
    c.text(x + 12, y, "keys", kText);
}

// One panel pair: a title, the values (keys marked) and under them their
// rate of change, both with the linear and the spline path.
struct PairText {
    std::string title, value_axis, rate_axis;
};

void draw_panels(Canvas& c, int top, const PairText& text, const Series& val, const Series& vel,
                 const std::vector<Frame>& keys, const std::vector<double>& key_values, Frame from,
                 Frame to) {
    c.text(80, top + 8,
           text.title + "   frames " + std::to_string(from) + ".." + std::to_string(to), kText, 2);
    legend(c, kPlotW - 260, top + 12);

    const Box value_box{80, top + 40, kPlotW - 100, 280};
    const Box velocity_box{80, top + 360, kPlotW - 100, 140};
    double lo = 0, hi = 0;
    value_range(val, false, lo, hi);
    Panel vp(c, value_box, from, to, lo, hi);
    vp.frame_and_axes(text.value_axis);
    vp.key_lines(keys);
    vp.curve(val.linear, kLinear);
    vp.curve(val.spline, kSpline);
    vp.key_marks(keys, key_values);

    value_range(vel, true, lo, hi);
    Panel dp(c, velocity_box, from, to, lo, hi);
    dp.frame_and_axes(text.rate_axis);
    dp.key_lines(keys);
    dp.curve(vel.linear, kLinear);
    dp.curve(vel.spline, kSpline);
    c.text(kPlotW / 2 - text_width("frame") / 2, top + kPairH - 20, "frame", kAxis);
}

// An orientation track: its angular speed in degrees per frame (slerp steps
// at every key, squad glides through them), and under it how much the
// angular velocity changes from one frame to the next (slerp's jumps at the
// keys are spikes; squad stays low).
void draw_orientation(Canvas& c, int top, const Track& t, Frame from, Frame to) {
    Series speed, change;
    for (const EvalMode mode : {EvalMode::linear, EvalMode::spline}) {
        std::vector<double>& s = mode == EvalMode::linear ? speed.linear : speed.spline;
        std::vector<double>& d = mode == EvalMode::linear ? change.linear : change.spline;
        std::array<double, 3> prev = angular_velocity(t, from - 1, mode);
        for (Frame f = from; f <= to; ++f) {
            const std::array<double, 3> w = angular_velocity(t, f, mode);
            s.push_back(std::hypot(w[0], w[1], w[2]));
            d.push_back(std::hypot(w[0] - prev[0], w[1] - prev[1], w[2] - prev[2]));
            prev = w;
        }
    }
    std::vector<Frame> keys;
    std::vector<double> key_values;
    for (const Key& k : t.keys) {
        keys.push_back(k.frame);
        const std::array<double, 3> w = angular_velocity(t, k.frame, EvalMode::spline);
        key_values.push_back(std::hypot(w[0], w[1], w[2]));
    }
    draw_panels(c, top,
                {t.name + "   (orientation)", "angular speed (degrees per frame)",
                 "change of angular velocity (degrees per frame, per frame)"},
                speed, change, keys, key_values, from, to);
}

void draw_pair(Canvas& c, int top, const Track& t, int dim, Frame from, Frame to) {
    Series val, vel;
    double buf[kMaxDims];
    const double unit = to_real(t, 1); // real units per raw unit
    const auto count =
        static_cast<std::size_t>(std::max<std::int64_t>(0, std::int64_t{to} - from + 1));
    std::vector<TrackValue> linear(count), spline(count);
    sample_frames(t, from, count, EvalMode::linear, linear.data());
    sample_frames(t, from, count, EvalMode::spline, spline.data());
    for (Frame f = from; f <= to; ++f) {
        const auto k = static_cast<std::size_t>(f - from);
        val.linear.push_back(to_real(t, linear[k][static_cast<std::size_t>(dim)]));
        val.spline.push_back(to_real(t, spline[k][static_cast<std::size_t>(dim)]));
        sample_derivative(t, f, EvalMode::linear, buf);
        vel.linear.push_back(buf[dim] * unit);
        sample_derivative(t, f, EvalMode::spline, buf);
        vel.spline.push_back(buf[dim] * unit);
    }
    std::vector<Frame> keys;
    std::vector<double> key_values;
    for (const Key& k : t.keys) {
        keys.push_back(k.frame);
        key_values.push_back(
            to_real(t, sample(t, k.frame, EvalMode::spline)[static_cast<std::size_t>(dim)]));
    }

    std::string title = t.name;
    if (t.dims > 1) title += "[" + std::to_string(dim) + "]";
    title += t.angle ? "   (turns)" : "   (q=" + std::to_string(t.q) + ")";
    draw_panels(c, top, {title, "value", "velocity (per frame)"}, val, vel, keys, key_values, from,
                to);
}

// The frames from the first key to the last of the named tracks, with a
// margin of a twentieth of that span (at least 10 frames) on each side.
struct KeyRange {
    Frame from, to;
};
KeyRange key_range(const TrackSet& set, const std::vector<std::string>& names, Frame last) {
    Frame lo = last, hi = 0;
    for (const std::string& n : names)
        for (const Key& k : set.tracks[static_cast<std::size_t>(set.find(n))].keys) {
            lo = std::min(lo, k.frame);
            hi = std::max(hi, k.frame);
        }
    if (lo > hi) return {0, last};
    const Frame margin = std::max<Frame>(10, (hi - lo) / 20);
    return {std::max<Frame>(0, lo - margin), std::min(last, hi + margin)};
}

int run_plot(const PlotArgs& a) {
    refuse_other_extension("--out", a.out, ".png", "knot plot writes PNG");
    refuse_terminal_stdout("--out", a.out);
    refuse_output_clashes({{"--tracks", a.tracks}}, {{"--out", a.out}});
    const Frame last = demo_frame_count() - 1;
    const FrameRange range = parse_frame_range(a.from, a.to, last);
    Frame from = range.from, to = range.to;
    int pairs = 0;
    for (const std::string& n : a.names) {
        const TrackRequirement* req = nullptr;
        for (const TrackRequirement& r : demo_requirements())
            if (r.name == n) req = &r;
        if (!req) throw UsageError("unknown track '" + n + "' (knot tracks list names them all)");
        pairs += req->orientation ? 1 : req->dims; // an orientation is one angular-speed pair
    }
    if (pairs > kMaxPairs)
        throw UsageError("too many panels: " + std::to_string(pairs) + " dimensions, at most " +
                         std::to_string(kMaxPairs) + " in one plot");
    const LoadedDemo loaded = load_demo_or_fail(a.tracks);
    const TrackSet& set = loaded.tracks;
    check_output_path(a.out); // before the drawing, not after
    // An end not given is the tracks' own keys', not the whole demo's: a
    // scene's track would otherwise fill a fifth of the width. (Where that
    // falls on the wrong side of the end that is given, the demo's edge.)
    const KeyRange keys = key_range(set, a.names, last);
    if (a.from.empty()) from = keys.from <= to ? keys.from : 0;
    if (a.to.empty()) to = keys.to >= from ? keys.to : last;
    if (from == to)
        throw UsageError("a plot needs two frames or more, not frame " + std::to_string(from) +
                         " alone");
    for (const std::string& n : a.names) {
        const Track& t = set.tracks[static_cast<std::size_t>(set.find(n))];
        const bool inside = std::any_of(t.keys.begin(), t.keys.end(), [&](const Key& k) {
            return k.frame >= from && k.frame <= to;
        });
        if (!t.keys.empty() && !inside)
            std::fprintf(stderr,
                         "knot plot: note: track '%s' has no key within frames %d..%d (its keys: "
                         "frames %d..%d)\n",
                         n.c_str(), static_cast<int>(from), static_cast<int>(to),
                         static_cast<int>(t.keys.front().frame),
                         static_cast<int>(t.keys.back().frame));
    }

    Canvas canvas(kPlotW, kPairH * pairs, kBackground);
    int top = 0;
    for (const std::string& n : a.names) {
        const Track& t = set.tracks[static_cast<std::size_t>(set.find(n))];
        if (t.orientation) {
            draw_orientation(canvas, top, t, from, to);
            top += kPairH;
            continue;
        }
        for (int d = 0; d < t.dims; ++d, top += kPairH)
            draw_pair(canvas, top, t, d, from, to);
    }
    write_png(a.out, canvas.pixels(), canvas.width(), canvas.height(), canvas.width());
    if (a.out != "-") // else stdout is the PNG
        std::printf("knot plot: %s (%dx%d, frames %d..%d)\n", shown_path(a.out).c_str(),
                    canvas.width(), canvas.height(), static_cast<int>(from), static_cast<int>(to));
    return 0;
}

} // namespace

void add_plot_command(CLI::App& app, Registry& registry) {
    auto a = std::make_shared<PlotArgs>();
    CLI::App* sub = app.add_subcommand(
        "plot", "Plot tracks over time: linear and spline paths, keys, velocity");
    sub->footer(
        "One 960x540 panel pair per dimension: the value (linear orange, spline blue, keys as "
        "squares)\n"
        "and under it the velocity in units per frame, where the linear path jumps at every key.\n"
        "An orientation track is one pair: its angular speed in degrees per frame (slerp and "
        "squad),\n"
        "and under it the change of its angular velocity from frame to frame.");
    sub->add_option("names", a->names, "the tracks to plot (knot tracks list names them)")
        ->type_name("NAME")
        ->required();
    sub->add_option("--out", a->out, "the PNG to write (atomically), or - for stdout")
        ->type_name("FILE.png")
        ->default_str("plot.png");
    sub->add_option("--from", a->from,
                    "first frame (default: the tracks' first key, less a margin)")
        ->type_name("FRAME");
    sub->add_option("--to", a->to,
                    "last frame, inclusive (default: the tracks' last key, plus a margin)")
        ->type_name("FRAME");
    sub->add_option("--tracks", a->tracks, kTracksOptionHelp)->type_name("FILE");
    registry.add(sub, [a] { return run_plot(*a); });
}

} // namespace knot::cli
