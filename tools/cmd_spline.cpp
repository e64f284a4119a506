// `knot spline`: the article's walkthrough from the shell. Builds one Hermite
// or Bezier segment from four rows (or a ramp from two), prints its basis and
// samples it.
#include "splines/segment.hpp"
#include "tools/commands.hpp"
#include "tools/json_writer.hpp"
#include "tools/parse_args.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace knot::cli {

namespace {

struct SplineArgs {
    std::string kind;
    std::vector<std::string> rows;
    std::vector<std::string> ts;
    bool json = false;
};

const char* kUsage =
    "usage: knot spline hermite|bezier ROW ROW ROW ROW [--t T]... [--json], or ramp ROW ROW";

// The segments this command builds, one row each.
struct SplineKind {
    const char* name;
    int rows;
    Segment (*make)(int dims, const Controls& rows); // throws SegmentRangeError
};
constexpr SplineKind kSplineKinds[] = {
    {"hermite", 4,
     [](int d, const Controls& c) { return make_segment(SegmentKind::hermite, d, c); }},
    {"bezier", 4, [](int d, const Controls& c) { return make_segment(SegmentKind::bezier, d, c); }},
    {"ramp", 2, [](int d, const Controls& c) { return make_ramp_segment(d, c[0], c[1]); }},
};

const SplineKind& find_kind(const std::string& name) {
    for (const SplineKind& k : kSplineKinds)
        if (name == k.name) return k;
    std::string names;
    for (const SplineKind& k : kSplineKinds)
        names += std::string(names.empty() ? "" : ", ") + k.name;
    throw UsageError("unknown segment kind '" + name + "': expected one of " + names + "; " +
                     kUsage);
}

// The rows as control points; every row must have as many values as the first.
Controls parse_controls(const SplineKind& kind, const std::vector<std::string>& rows, int& dims) {
    const int nrows = kind.rows;
    if (static_cast<int>(rows.size()) != nrows)
        throw UsageError("expected " + std::to_string(nrows) + " rows for " + kind.name + ", got " +
                         std::to_string(rows.size()) + "; " + kUsage);
    Controls controls{};
    dims = 0;
    for (int r = 0; r < nrows; ++r) {
        const std::vector<int> row = parse_row(rows[static_cast<std::size_t>(r)]);
        if (r == 0) dims = static_cast<int>(row.size());
        if (static_cast<int>(row.size()) != dims)
            throw UsageError("row " + std::to_string(r + 1) + " has " + std::to_string(row.size()) +
                             (row.size() == 1 ? " value" : " values") + ", row 1 has " +
                             std::to_string(dims) + "; " + kUsage);
        for (int d = 0; d < dims; ++d)
            controls[r][d] = static_cast<Value>(row[static_cast<std::size_t>(d)]);
    }
    return controls;
}

// One parameter evaluated three ways, per dimension.
struct Sample {
    std::vector<std::int32_t> precise, truncating;
    std::vector<double> exact;
};

Sample sample_at(const Segment& seg, int dims, Param t) {
    Value p[kMaxDims];
    std::int32_t tr[kMaxDims];
    eval_precise(seg, t, p);
    eval_truncating(seg, t, tr);
    Sample s;
    for (int d = 0; d < dims; ++d) {
        s.precise.push_back(p[d]);
        s.truncating.push_back(tr[d]);
        s.exact.push_back(eval_exact(seg, d, t));
    }
    return s;
}

template <class T> void json_array(JsonWriter& j, const std::vector<T>& v) {
    j.begin_array();
    for (const T& x : v)
        j.value(x);
    j.end_array();
}

void print_json(const SplineKind& kind, const Segment& seg, int dims,
                const std::vector<Param>& ts) {
    JsonWriter j;
    j.begin_object().member("kind", kind.name).key("basis").begin_array();
    for (int r = 0; r < 4; ++r) {
        j.begin_array();
        for (int d = 0; d < dims; ++d)
            j.value(seg.basis[r][d]);
        j.end_array();
    }
    j.end_array().key("samples").begin_array();
    for (Param t : ts) {
        const Sample s = sample_at(seg, dims, t);
        j.begin_object().member("t", t).key("precise");
        json_array(j, s.precise);
        j.key("truncating");
        if (t < kParamOne)
            json_array(j, s.truncating);
        else
            j.null(); // the truncating Horner stops at t = 32767
        j.key("exact");
        json_array(j, s.exact);
        j.end_object();
    }
    j.end_array().end_object();
    std::printf("%s\n", j.text().c_str());
}

std::string text(std::int32_t v) {
    return std::to_string(v);
}
std::string text(double v) {
    return format_double(v);
}

template <class T> std::string spaced(const std::vector<T>& v) {
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i)
        out += (i ? " " : "") + text(v[i]);
    return out;
}

void print_table(const SplineKind& kind, const Segment& seg, int dims,
                 const std::vector<Param>& ts) {
    std::printf("%s segment, %d dimension%s\n", kind.name, dims, dims == 1 ? "" : "s");
    std::printf("basis matrix (computed once):\n");
    const char* names = "abcd";
    for (int r = 0; r < 4; ++r) {
        std::printf("  %c ", names[r]);
        for (int d = 0; d < dims; ++d)
            std::printf(" %8d", seg.basis[r][d]);
        std::printf("\n");
    }
    std::printf("%7s %-10s %-24s %-24s %s\n", "t", "tau", "precise", "truncating", "exact");
    for (Param t : ts) {
        const Sample s = sample_at(seg, dims, t);
        const std::string truncating =
            t == kParamOne ? "- (only t <= 32767)" : spaced(s.truncating);
        std::printf("%7d %-10s %-24s %-24s %s\n", t, format_double(QParam::to_double(t)).c_str(),
                    spaced(s.precise).c_str(), truncating.c_str(), spaced(s.exact).c_str());
    }
}

int run_spline(const SplineArgs& args) {
    const SplineKind& kind = find_kind(args.kind);
    int dims = 0;
    const Controls controls = parse_controls(kind, args.rows, dims);
    std::vector<Param> ts;
    for (const auto& t : args.ts)
        ts.push_back(parse_param(t));
    if (ts.empty()) ts = {0, kParamOne / 4, kParamOne / 2, 3 * kParamOne / 4, kParamOne};

    Segment seg;
    try {
        seg = kind.make(dims, controls);
    } catch (const SegmentRangeError& e) {
        std::fprintf(stderr, "knot: %s\n", e.what());
        return 1;
    }
    if (args.json)
        print_json(kind, seg, dims, ts);
    else
        print_table(kind, seg, dims, ts);
    return 0;
}

} // namespace

void add_spline_command(CLI::App& app, Registry& registry) {
    auto args = std::make_shared<SplineArgs>();
    CLI::App* sub = app.add_subcommand(
        "spline", "Build one Hermite, Bezier or ramp segment, print its basis and evaluate it");
    sub->add_option("kind", args->kind,
                    "hermite (rows p0 p1 g0 g1), bezier (rows P0 P1 P2 P3) or ramp (rows p0 p1)")
        ->required();
    sub->add_option("rows", args->rows,
                    "four rows (two for ramp) of comma-separated int16 values, one per dimension")
        ->required()
        ->type_name("ROW")
        ->expected(-1); // one or more: the count is checked per kind (2..4 printed "x 2")
    sub->add_option("--t", args->ts,
                    "a parameter: a whole number is raw Q1.15, 0..32768 (32768 = 1.0); a hex word "
                    "like 0x4000 "
                    "is raw too; a number with a point (0.5, 1.0) is a fraction 0..1. A bare 1 is "
                    "refused as "
                    "ambiguous (write 1.0 or 0x1). Repeatable")
        ->type_name("T")
        ->allow_extra_args(false);
    sub->footer(
        "Columns: t (raw, 32768 = 1.0) and tau (t / 32768); precise: the exact value rounded to\n"
        "nearest, as the demo evaluates it; truncating: the classic 68000-style shift-truncate "
        "Horner\n"
        "(off by up to about 3, only for t <= 32767); exact: the value in double precision.");
    sub->add_flag("--json", args->json, "print one JSON object");
    registry.add(sub, [args] { return run_spline(*args); });
}

} // namespace knot::cli
