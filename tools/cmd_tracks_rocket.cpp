// `knot tracks export-rocket` and `knot tracks import-rocket`: the demo's
// tracks as a GNU Rocket project (.rocket XML) or Rocket's binary .track
// files, and back. Notes on what Rocket cannot carry go to stderr.
#include "engine/atomic_file.hpp"
#include "splines/rocket_map.hpp"
#include "splines/rocket_track_file.hpp"
#include "splines/shown_path.hpp"
#include "splines/track_file.hpp"
#include "tools/commands.hpp"
#include "tools/output_clash.hpp"
#include "tools/parse_args.hpp"
#include "tools/rocket_xml.hpp"
#include "tools/track_source.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace knot::cli {

namespace {

struct ExportArgs {
    std::string file;
    std::string track_files;
    std::string prefix = "sync";
    std::string tracks;
};

struct ImportArgs {
    std::vector<std::string> files;
    std::string out;
    std::string prefix = "sync";
    std::string tracks;
};

std::vector<std::uint8_t> bytes_of(const std::string& s) {
    return {s.begin(), s.end()};
}

void print_notes(const std::vector<std::string>& notes) {
    for (const std::string& n : notes)
        std::fprintf(stderr, "knot: note: %s\n", one_line(n).c_str());
}

// The last n characters of s, lower case (".ROCKET" is ".rocket").
std::string ends(const std::string& s, std::size_t n) {
    std::string e = s.size() >= n ? s.substr(s.size() - n) : std::string{};
    for (char& c : e)
        c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return e;
}

// A .track file goes into the --track-files folder, never beside or above it
// (a prefix "../x" or "/tmp/x", a name with ".." in it).
void refuse_outside(const std::string& prefix, const std::string& name, const std::string& what) {
    if (!stays_inside_folder(rocket_track_file_name(prefix, name)))
        throw UsageError(what + " puts .track files outside the --track-files folder");
}

int run_export(const ExportArgs& a) {
    if (a.file.empty() && a.track_files.empty())
        throw UsageError("export-rocket needs FILE.rocket, --track-files DIR or both");
    if (!a.file.empty() && a.file != "-" && ends(a.file, 7) != ".rocket")
        throw UsageError("export-rocket writes FILE.rocket, not '" + shown_path(a.file) + "'");
    refuse_terminal_stdout("export-rocket", a.file);
    refuse_output_clashes({{"--tracks", a.tracks}}, {{"", a.file}});
    if (!a.track_files.empty())
        refuse_outside(a.prefix, "NAME", "--prefix " + shown_path(a.prefix));
    const LoadedDemo loaded = load_demo_or_fail(a.tracks);
    const Timeline& clock = loaded.tracks.timeline; // the track file's timeline line
    const RocketExport e = export_rocket(loaded.tracks, clock);
    namespace fs = std::filesystem;
    // All the .track files or none: every one is written whole to its
    // temporary before the first is renamed into place (a full disk leaves no
    // half set), and before FILE.rocket, so that a folder that cannot be
    // written leaves no .rocket either.
    std::vector<std::unique_ptr<OutputFile>> files;
    if (!a.track_files.empty())
        for (const RocketTrack& t : e.tracks) {
            refuse_outside(a.prefix, t.name, "the Rocket track name '" + t.name + "'");
            const fs::path path =
                fs::path(a.track_files) / rocket_track_file_name(a.prefix, t.name);
            // Each .track file is an output like FILE.rocket (distinct names for distinct tracks).
            refuse_output_clashes({{"--tracks", a.tracks}},
                                  {{"", a.file}, {"--track-files", path.string()}});
            make_folder(path.parent_path().string());
            files.push_back(std::make_unique<OutputFile>(path.string()));
            const std::vector<std::uint8_t> bytes = write_rocket_track(t);
            files.back()->write(bytes.data(), bytes.size());
        }
    print_notes(e.notes);
    std::size_t keys = 0;
    for (const RocketTrack& t : e.tracks)
        keys += t.keys.size();
    // Rows enough for the whole demo, within Rocket's 32 bits.
    const std::int64_t rows = std::max(
        e.rows, std::min(frame_to_row(clock, demo_frame_count() - 1) + 1, kMaxRocketRow + 1));
    // With the project on stdout ("-"), what was written is said on stderr.
    std::FILE* said = a.file == "-" ? stderr : stdout;
    if (!a.file.empty()) {
        write_file_atomic(a.file, bytes_of(write_rocket_xml(e.tracks, rows)));
        std::fprintf(said, "wrote %s: %zu Rocket tracks, %zu keys, %lld rows\n",
                     shown_output(a.file).c_str(), e.tracks.size(), keys,
                     static_cast<long long>(rows));
    }
    if (!a.track_files.empty()) {
        for (const auto& f : files)
            f->commit();
        std::fprintf(said, "wrote %zu .track files (%zu keys) into %s as %s\n", e.tracks.size(),
                     keys, shown_path(a.track_files).c_str(),
                     shown_path(rocket_track_file_name(a.prefix, "NAME")).c_str());
    }
    return 0;
}

// Reads one file's Rocket tracks onto all; seen: each name's place in all.
void read_input(const std::string& path, const std::string& prefix, const Timeline& c,
                std::vector<RocketTrack>& all, std::unordered_map<std::string, std::size_t>& seen) {
    const std::string shown = shown_path(path);
    std::string bytes, why;
    if (!read_track_text(path, bytes, why))
        throw std::runtime_error("cannot read " + shown + ": " + why);
    std::vector<RocketTrack> got;
    if (ends(path, 7) == ".rocket") {
        RocketProject project;
        if (!read_rocket_xml(bytes, path, project, why)) throw std::runtime_error(why);
        const bool bpm_differs = project.bpm && Ratio{*project.bpm, 1} != c.bpm;
        const bool rpb_differs =
            project.rows_per_beat && Ratio{*project.rows_per_beat, 1} != c.rows_per_beat;
        if (bpm_differs || rpb_differs)
            std::fprintf(stderr,
                         "knot: note: %s is set to %s bpm, %s rows a beat; its rows are read with "
                         "the timeline's, %s bpm and %s rows a beat\n",
                         shown.c_str(),
                         project.bpm ? std::to_string(*project.bpm).c_str()
                                     : format_ratio(c.bpm).c_str(),
                         project.rows_per_beat ? std::to_string(*project.rows_per_beat).c_str()
                                               : format_ratio(c.rows_per_beat).c_str(),
                         format_ratio(c.bpm).c_str(), format_ratio(c.rows_per_beat).c_str());
        got = std::move(project.tracks);
    } else if (ends(path, 6) == ".track") {
        RocketTrack t;
        t.origin = shown;
        if (!rocket_track_name_of_file(path, prefix, t.name, why))
            throw std::runtime_error(shown + ": error: " + why + " (see --prefix)");
        const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
        if (!read_rocket_track({data, bytes.size()}, t, why))
            throw std::runtime_error(shown + ": error: " + why);
        got.push_back(std::move(t));
    } else {
        throw UsageError("import-rocket reads FILE.rocket or FILE.track, not '" + shown + "'");
    }
    for (RocketTrack& t : got) {
        if (const auto [it, fresh] = seen.emplace(t.name, all.size()); !fresh)
            throw std::runtime_error(t.origin + ": error: Rocket track '" + t.name +
                                     "' given twice (expected each track once; the first is at " +
                                     all[it->second].origin + ")");
        all.push_back(std::move(t));
    }
}

int run_import(const ImportArgs& a) {
    // --out may be the --tracks file (the Rocket keys merged into it, as the
    // player's save does): it is read whole before the file is replaced.
    std::vector<NamedPath> inputs;
    for (const std::string& f : a.files)
        inputs.push_back({"", f});
    refuse_output_clashes(inputs, {{"--out", a.out}});
    const LoadedDemo loaded = load_demo_or_fail(a.tracks);
    const Timeline& timeline = loaded.tracks.timeline;
    std::vector<RocketTrack> rocket;
    std::unordered_map<std::string, std::size_t> seen;
    for (const std::string& f : a.files)
        read_input(f, a.prefix, timeline, rocket, seen);
    // Only the demo's tracks: a file with others would be refused by every command.
    const RocketImportSet s = import_rocket(loaded.tracks, rocket, timeline);
    print_notes(s.notes);
    if (!s.errors.empty()) {
        for (const std::string& e : s.errors)
            std::fprintf(stderr, "knot: %s\n", one_line(e).c_str());
        throw std::runtime_error(std::to_string(s.errors.size()) + " track" +
                                 (s.errors.size() == 1 ? "" : "s") +
                                 " could not be imported; nothing was written");
    }
    write_file_atomic(a.out.empty() ? "-" : a.out, write_track_file(s.set));
    if (a.out.empty()) return 0;
    std::fprintf(stderr, "knot: wrote %s: %zu tracks from %zu Rocket tracks\n",
                 shown_path(a.out).c_str(), s.set.tracks.size(), rocket.size());
    return 0;
}

} // namespace

void add_tracks_rocket_commands(CLI::App& tracks, Registry& registry) {
    auto e = std::make_shared<ExportArgs>();
    CLI::App* ex = tracks.add_subcommand(
        "export-rocket", "Write the tracks as a GNU Rocket project (.rocket) and/or .track files");
    ex->footer(
        "A track of n dimensions is n Rocket tracks NAME.x .. NAME.w (NAME.0 .. NAME.7 above 4);\n"
        "rows are frames through the timeline line (default 125 bpm, 8 rows a beat: 3 frames a "
        "row);\n"
        "what Rocket cannot carry (tangents, keys off the rows) is reported on stderr.");
    ex->add_option("file", e->file, "the Qt editor project to write (FILE.rocket, or - for stdout)")
        ->type_name("FILE.rocket");
    ex->add_option("--track-files", e->track_files,
                   "also (or instead) write Rocket's binary PREFIX_NAME.track files into DIR")
        ->type_name("DIR");
    ex->add_option("--prefix", e->prefix,
                   "the .track files' prefix (the demo's sync_create_device base)")
        ->default_str("sync");
    ex->add_option("--tracks", e->tracks, kTracksOptionHelp)->type_name("FILE");
    registry.add(ex, [e] { return run_export(*e); });

    auto i = std::make_shared<ImportArgs>();
    CLI::App* im = tracks.add_subcommand(
        "import-rocket", "Read a .rocket project or .track files back into a knot track file");
    im->footer(
        "Tracks the demo knows keep their attributes (q, angle, dims, rocket=) and take the\n"
        "Rocket keys; demo tracks with no Rocket keys keep their own keys; other Rocket tracks\n"
        "(columns the demo does not read) are left out, each with a note.");
    im->add_option("files", i->files,
                   "FILE.rocket (Qt editor or RocketEditor) or PREFIX_NAME.track files")
        ->required()
        ->type_name("FILE");
    im->add_option("--out", i->out, "write the track file here (atomically) instead of stdout")
        ->type_name("FILE");
    im->add_option("--prefix", i->prefix, "the .track files' prefix")->default_str("sync");
    im->add_option("--tracks", i->tracks,
                   "the track file whose tracks the demo knows (default: built-in)")
        ->type_name("FILE");
    registry.add(im, [i] { return run_import(*i); });
}

} // namespace knot::cli
