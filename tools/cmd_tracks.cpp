// `knot tracks dump|check|sample`: the demo's tracks as text, validated, and
// sampled at every frame for gnuplot, a spreadsheet or a script.
#include "effects/demo.hpp"
#include "engine/atomic_file.hpp"
#include "splines/track.hpp"
#include "tools/commands.hpp"
#include "tools/json_writer.hpp"
#include "tools/parse_args.hpp"
#include "tools/track_source.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace knot::cli {

namespace {

struct DumpArgs {
    std::string out;
};

struct CheckArgs {
    std::string file;
};

struct ListArgs {
    std::string tracks;
};

struct SampleArgs {
    std::vector<std::string> names;
    std::string from, to;
    std::string interp = "spline";
    std::string tracks;
    bool csv = false;
};

int run_dump(const DumpArgs& a) {
    write_file_atomic(a.out.empty() ? "-" : a.out, default_tracks_text());
    return 0;
}

int run_check(const CheckArgs& a) {
    const LoadOutcome out = load_demo(a.file);
    if (!out.loaded) {
        for (const std::string& e : out.errors)
            std::fprintf(stderr, "%s\n", e.c_str());
        const std::size_t n = out.errors.size();
        std::fprintf(stderr, "%s: %zu error%s\n", out.name.c_str(), n, n == 1 ? "" : "s");
        return 1;
    }
    // The keys of the tracks the file gives (the others are the built-in ones).
    int keys = 0;
    for (const std::string& name : out.from_file)
        keys += static_cast<int>(
            out.loaded->tracks.tracks[static_cast<std::size_t>(out.loaded->tracks.find(name))]
                .keys.size());
    const std::size_t tracks = out.from_file.size();
    std::printf("%s: OK, %zu track%s, %d key%s\n", out.name.c_str(), tracks, tracks == 1 ? "" : "s",
                keys, keys == 1 ? "" : "s");
    if (!out.note.empty()) std::printf("%s\n", out.note.c_str());
    return 0;
}

// One row per track the demo reads: where its values come from and what they mean.
int run_list(const ListArgs& a) {
    // One load: the table says where each track is from, no note besides.
    LoadOutcome outcome = load_demo(a.tracks);
    const std::vector<std::string> from_file = outcome.from_file;
    const LoadedDemo loaded = loaded_or_fail(std::move(outcome));
    const TrackSet& set = loaded.tracks;
    int width = 5; // the longest name, for the columns
    for (const TrackRequirement& r : demo_requirements())
        width = std::max(width, static_cast<int>(r.name.size()));
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "%-*s %4s  %-12s %-8s %4s%s\n", width, "track", "dims", "unit",
                  "scene", "keys", a.tracks.empty() ? "" : "  from");
    out += line;
    for (const TrackRequirement& r : demo_requirements()) {
        const Track& t = set.tracks[static_cast<std::size_t>(set.find(r.name))];
        const bool mine = std::find(from_file.begin(), from_file.end(), r.name) != from_file.end();
        std::snprintf(line, sizeof line, "%-*s %4d  %-12s %-8s %4zu%s\n", width, r.name.c_str(),
                      r.dims, unit_name(r.unit), r.scene.empty() ? "(all)" : r.scene.c_str(),
                      t.keys.size(),
                      a.tracks.empty() ? ""
                      : mine           ? "  file"
                                       : "  built-in");
        out += line;
    }
    write_file_atomic("-", out);
    return 0;
}

// The interpolation actually used leaving a key in this mode.
const char* effective_interp(Interp interp, EvalMode mode) {
    if (mode == EvalMode::linear && interp_info(interp).shape != SegmentShape::hold)
        return interp_name(Interp::linear);
    return interp_name(interp);
}

// "plain", "angle" or "orientation" (a Q14 quaternion w x y z).
const char* track_kind(const Track& t) {
    return t.orientation ? "orientation" : t.angle ? "angle" : "plain";
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

// The tracks named on the command line (checked against the demo before any
// file is read), or every track when none is named.
void check_names(const std::vector<std::string>& names) {
    for (const std::string& n : names) {
        bool known = false;
        for (const TrackRequirement& r : demo_requirements())
            known = known || r.name == n;
        if (!known) throw UsageError("unknown track '" + n + "' (knot tracks list names them all)");
    }
}

std::vector<const Track*> chosen_tracks(const TrackSet& set,
                                        const std::vector<std::string>& names) {
    std::vector<const Track*> chosen;
    if (names.empty())
        for (const Track& t : set.tracks)
            chosen.push_back(&t);
    for (const std::string& n : names)
        chosen.push_back(&set.tracks[static_cast<std::size_t>(set.find(n))]);
    return chosen;
}

// A track's value at every frame of from..to, sampled in batches (sample_frames).
std::vector<TrackValue> values_of(const Track& t, Frame from, Frame to, EvalMode mode) {
    std::vector<TrackValue> values(static_cast<std::size_t>(to - from + 1));
    sample_frames(t, from, values.size(), mode, values.data());
    return values;
}

std::string sample_csv(const std::vector<const Track*>& chosen, Frame from, Frame to,
                       EvalMode mode) {
    std::string out = "frame";
    for (const Track* t : chosen)
        for (int d = 0; d < t->dims; ++d) {
            out += ',';
            out += csv_field(t->dims == 1 ? t->name : t->name + "[" + std::to_string(d) + "]");
        }
    out += "\n";
    std::vector<std::vector<TrackValue>> values;
    for (const Track* t : chosen)
        values.push_back(values_of(*t, from, to, mode));
    for (Frame f = from; f <= to; ++f) {
        out += std::to_string(f);
        for (std::size_t i = 0; i < chosen.size(); ++i) {
            const Track* t = chosen[i];
            const TrackValue& v = values[i][static_cast<std::size_t>(f - from)];
            for (int d = 0; d < t->dims; ++d) {
                out += ',';
                out += format_double(to_real(*t, v[static_cast<std::size_t>(d)]));
            }
        }
        out += "\n";
    }
    return out;
}

// One track's JSON object: what it is, its keys, and its value at every frame.
void track_json(JsonWriter& j, const Track& t, Frame from, Frame to, EvalMode mode) {
    j.begin_object()
        .member("name", t.name)
        .member("kind", track_kind(t))
        .member("dims", t.dims)
        .member("q", t.q)
        .key("keys")
        .begin_array();
    for (const Key& k : t.keys)
        j.value(k.frame);
    j.end_array().key("modes").begin_array();
    for (const Key& k : t.keys)
        j.value(effective_interp(k.interp, mode));
    j.end_array();
    const std::vector<TrackValue> values = values_of(t, from, to, mode);
    for (const bool real : {false, true}) {
        j.key(real ? "values" : "raw").begin_array();
        for (const TrackValue& v : values) {
            j.begin_array();
            for (int d = 0; d < t.dims; ++d) {
                const std::int32_t r = v[static_cast<std::size_t>(d)];
                if (real)
                    j.value(to_real(t, r));
                else
                    j.value(r);
            }
            j.end_array();
        }
        j.end_array();
    }
    j.end_object();
}

std::string sample_json(const std::vector<const Track*>& chosen, Frame from, Frame to,
                        EvalMode mode) {
    JsonWriter j;
    j.begin_object()
        .member("fps", kFramesPerSecond)
        .key("frames")
        .begin_array()
        .value(from)
        .value(to)
        .end_array()
        .member("interp", mode == EvalMode::linear ? "linear" : "spline")
        .key("tracks")
        .begin_array();
    for (const Track* t : chosen)
        track_json(j, *t, from, to, mode);
    j.end_array().end_object();
    return j.text() + "\n";
}

int run_sample(const SampleArgs& a) {
    const Frame last = demo_frame_count() - 1;
    const FrameRange range = parse_frame_range(a.from, a.to, last);
    const EvalMode mode = a.interp == "linear" ? EvalMode::linear : EvalMode::spline;
    check_names(a.names);
    const LoadedDemo loaded = load_demo_or_fail(a.tracks);
    const std::vector<const Track*> chosen = chosen_tracks(loaded.tracks, a.names);
    write_file_atomic("-", a.csv ? sample_csv(chosen, range.from, range.to, mode)
                                 : sample_json(chosen, range.from, range.to, mode));
    return 0;
}

} // namespace

void add_tracks_command(CLI::App& app, Registry& registry) {
    CLI::App* tracks = app.add_subcommand(
        "tracks",
        "The demo's tracks: list them, write them out, validate a file, sample them, Rocket files");
    tracks->require_subcommand(1);

    auto dump = std::make_shared<DumpArgs>();
    CLI::App* d = tracks->add_subcommand(
        "dump", "Write the built-in track file (to edit it and use it with --tracks)");
    d->add_option("--out", dump->out, "write to FILE (atomically) instead of stdout")
        ->type_name("FILE");
    registry.add(d, [dump] { return run_dump(*dump); });

    auto list = std::make_shared<ListArgs>();
    CLI::App* l = tracks->add_subcommand(
        "list", "The tracks the demo reads: name, dimensions, unit, scene, key count");
    l->add_option("--tracks", list->tracks, "a track file: also say which tracks come from it")
        ->type_name("FILE");
    registry.add(l, [list] { return run_list(*list); });

    auto check = std::make_shared<CheckArgs>();
    CLI::App* c = tracks->add_subcommand("check", "Validate a track file against the demo: print "
                                                  "every error (exit 1), or a one-line OK summary");
    c->add_option("file", check->file, "the track file")->required()->type_name("FILE");
    registry.add(c, [check] { return run_check(*check); });

    auto s = std::make_shared<SampleArgs>();
    CLI::App* sm = tracks->add_subcommand(
        "sample", "The value of tracks at every frame, as JSON (default) or CSV");
    sm->footer(
        "JSON: "
        "{\"fps\":50,\"frames\":[from,to],\"interp\":\"spline\",\"tracks\":[{\"name\",\"kind\" "
        "(plain, angle or orientation),\"dims\",\"q\",\n"
        "\"keys\" (key frames),\"modes\" (interpolation leaving each key, as used in this mode),\n"
        "\"raw\" (int values, one array per frame; orientation: [w,x,y,z] in Q14),\"values\" (raw "
        "/ 2^q; angle tracks in turns)}]}.\n"
        "CSV: a header row (frame, then each track, NAME[d] per dimension), one row per frame, "
        "real units.");
    sm->add_option("names", s->names, "tracks to sample (default: every track)")->type_name("NAME");
    sm->add_option("--from", s->from, "first frame (default 0)")->type_name("FRAME");
    sm->add_option("--to", s->to, "last frame, inclusive (default: the demo's last frame)")
        ->type_name("FRAME");
    sm->add_option("--interp", s->interp, "spline or linear")
        ->check(CLI::IsMember({"spline", "linear"}))
        ->default_str("spline");
    sm->add_flag("--csv", s->csv, "one row per frame instead of JSON");
    sm->add_option("--tracks", s->tracks, kTracksOptionHelp)->type_name("FILE");
    registry.add(sm, [s] { return run_sample(*s); });

    add_tracks_rocket_commands(*tracks, registry);
}

} // namespace knot::cli
