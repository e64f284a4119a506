// Rocket <-> knot tracks: names per dimension, rows through the row clock,
// float values rounded exactly to the raw step, key types through the kinds
// table, and a note for everything one side cannot carry.
#include "splines/rocket_map.hpp"

#include "splines/decimal.hpp"
#include "splines/rounding.hpp"
#include "splines/track_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <unordered_map>

namespace knot {

namespace {

DecimalScale value_scale(const Track& t) {
    if (t.angle) return {8192, 45}; // 65536 binary angle units per 360 degrees
    return {std::int64_t{1} << std::clamp(t.q, 0, 15), 1};
}

std::int64_t value_lo(const Track& t) {
    return t.angle ? -kAngleLimit : kValueMin;
}
std::int64_t value_hi(const Track& t) {
    return t.angle ? kAngleLimit : kValueMax;
}

std::string real_text(const Track& t, std::int64_t raw) {
    return format_decimal(raw, value_scale(t));
}

std::string float_text(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// "frames 0, 3, 6" for a note, cut after ten.
std::string frame_list(const std::vector<Frame>& frames) {
    std::string s = frames.size() == 1 ? "frame " : "frames ";
    for (std::size_t i = 0; i < frames.size() && i < 10; ++i)
        s += (i == 0 ? "" : ", ") + std::to_string(frames[i]);
    if (frames.size() > 10) s += ", ... (" + std::to_string(frames.size()) + " keys)";
    return s;
}

const RocketKey* key_at(const RocketTrack& t, std::int64_t row) {
    const auto it = std::lower_bound(t.keys.begin(), t.keys.end(), row,
                                     [](const RocketKey& k, std::int64_t r) { return k.row < r; });
    return it != t.keys.end() && it->row == row ? &*it : nullptr;
}

// NAME.x -> (NAME, 0); NAME.3 -> (NAME, 3); anything else: dimension -1.
int dimension_suffix(const std::string& name, std::string& base) {
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 2 != name.size()) return -1;
    const char c = name.back();
    base = name.substr(0, dot);
    if (c >= 'x' && c <= 'z') return c - 'x';
    if (c == 'w') return 3;
    if (c >= '0' && c <= '7') return c - '0';
    return -1;
}

bool letter_suffix(const std::string& name) {
    const char c = name.back();
    return c == 'x' || c == 'y' || c == 'z' || c == 'w';
}

} // namespace

bool set_rocket_key(RocketTrack& t, const RocketKey& key) {
    const auto it = std::lower_bound(t.keys.begin(), t.keys.end(), key.row,
                                     [](const RocketKey& k, std::int64_t r) { return k.row < r; });
    if (it != t.keys.end() && it->row == key.row) {
        *it = key;
        return true;
    }
    if (t.keys.size() >= static_cast<std::size_t>(kMaxKeysPerTrack)) return false;
    t.keys.insert(it, key);
    return true;
}

bool delete_rocket_key(RocketTrack& t, std::int64_t row) {
    const auto it = std::lower_bound(t.keys.begin(), t.keys.end(), row,
                                     [](const RocketKey& k, std::int64_t r) { return k.row < r; });
    if (it == t.keys.end() || it->row != row) return false;
    t.keys.erase(it);
    return true;
}

Interp interp_of_rocket_type(const Track& track, int type) {
    if (type < 0 || type >= kRocketTypeCount) return Interp::step;
    return type == 1 ? track.rocket : kRocketTypes[type];
}

int rocket_type_of(Interp interp) {
    for (int type = 0; type < kRocketTypeCount; ++type)
        if (type != 1 && kRocketTypes[type] == interp) return type;
    return 1;
}

bool frame_on_row(const Timeline& c, std::int64_t frame, std::int64_t& row) {
    // The row nearest the frame's exact position, frame / frames_per_row
    // (halves up): with several rows a frame, the row the key is written at
    // (r2000 is row 2000, not the last row of its frame).
    const Ratio fpr = frames_per_row(c);
    row = static_cast<std::int64_t>(
        floor_div_wide(2 * Wide{frame} * fpr.den + fpr.num, 2 * Wide{fpr.num}));
    // A tie of rounding can put the row that reads back as this frame one to
    // either side of the nearest.
    for (std::int64_t cand : {row, row - 1, row + 1})
        if (row_to_frame(c, cand) == frame) {
            row = cand;
            return true;
        }
    return false;
}

std::vector<std::string> rocket_names(const Track& track) {
    // A quaternion's four numbers are no four independent columns a person
    // could edit: orientation tracks stay in knot's own file.
    if (track.orientation) return {};
    const int dims = std::clamp(track.dims, 1, kMaxDims);
    if (dims == 1) return {track.name};
    std::vector<std::string> names;
    for (int d = 0; d < dims; ++d)
        names.push_back(track.name + "." +
                        (dims <= 4 ? std::string(1, "xyzw"[d]) : std::to_string(d)));
    return names;
}

RawFromRocket raw_from_rocket(const Track& track, float value) {
    const DecimalScale s = value_scale(track);
    const std::int64_t lo = value_lo(track), hi = value_hi(track);
    const double v = value;
    // Far out of range (or not finite): clamp by sign without exact arithmetic.
    if (!(std::fabs(v) * static_cast<double>(s.num) / static_cast<double>(s.den) < 0x1p32))
        return {v < 0 ? lo : hi, true};
    // v = m * 2^e exactly, with |m| < 2^24 (a float's significand).
    int exp = 0;
    const double f = std::frexp(v, &exp);
    const auto m = static_cast<std::int64_t>(std::ldexp(f, 24));
    const int e = exp - 24;
    std::int64_t n = 0, d = s.den;
    if (e >= 0) {
        n = (m << e) * s.num; // |m << e| = |v| < 2^32 * 45 / 8192
    } else if (-e <= 55) {
        n = m * s.num;
        d = s.den << -e;
    } else {
        return {0, false}; // |v| < 2^-32: under half a raw step in every format
    }
    const std::int64_t raw = div_round(n, d); // halves away from zero
    if (raw < lo) return {lo, true};
    if (raw > hi) return {hi, true};
    return {raw, false};
}

float rocket_from_raw(const Track& track, std::int64_t raw) {
    if (track.angle) return static_cast<float>(static_cast<double>(raw) * 45.0 / 8192.0);
    return static_cast<float>(std::ldexp(static_cast<double>(raw), -std::clamp(track.q, 0, 15)));
}

double rocket_value_at(const RocketTrack& t, std::int64_t row) {
    if (t.keys.empty()) return 0;
    const auto it = std::upper_bound(t.keys.begin(), t.keys.end(), row,
                                     [](std::int64_t r, const RocketKey& k) { return r < k.row; });
    if (it == t.keys.begin()) return t.keys.front().value;
    const RocketKey& a = *(it - 1);
    if (it == t.keys.end()) return a.value;
    const RocketKey& b = *it;
    const double tau = static_cast<double>(row - a.row) / static_cast<double>(b.row - a.row);
    double w = 0;
    switch (a.type) {
    case 1:
        w = tau;
        break;
    case 2:
        w = tau * tau * (3 - 2 * tau);
        break;
    case 3:
        w = tau * tau;
        break;
    default:
        break; // step
    }
    return a.value + (static_cast<double>(b.value) - a.value) * w;
}

namespace {

// A note that may repeat for every key (an editor can send thousands): the
// first one, and how many more there were like it.
struct RepeatedNote {
    std::string first;
    std::size_t more = 0;
    void add(std::string text) {
        if (first.empty())
            first = std::move(text);
        else
            ++more;
    }
    void emit(std::vector<std::string>& notes) const {
        if (first.empty()) return;
        notes.push_back(more == 0 ? first
                                  : first + " (and " + std::to_string(more) + " more like it)");
    }
};

} // namespace

RocketExport export_rocket(const TrackSet& set, const Timeline& clock) {
    RocketExport out;
    for (const Track& t : set.tracks) {
        if (t.orientation) {
            out.notes.push_back(
                "track '" + t.name +
                "' is an orientation track: not exported (Rocket has no rotation keys)");
            continue;
        }
        const std::vector<std::string> names = rocket_names(t);
        const std::size_t first = out.tracks.size();
        for (const std::string& n : names)
            out.tracks.push_back({n, {}, {}});
        const bool resolved = t.built && t.resolved.size() == t.keys.size();
        std::vector<Frame> tangents, changed, params, inexact;
        std::int64_t last_row = std::numeric_limits<std::int64_t>::min();
        Frame last_frame = 0;
        // One line a track for keys off the rows (a fine track on a coarse
        // timeline has one a key): the first said in full, the rest listed.
        std::vector<Frame> off_rows;
        std::string first_off_row;
        // Keys left out: the first of each kind in full, then how many more.
        RepeatedNote before_zero, past_last, shared;
        for (std::size_t i = 0; i < t.keys.size(); ++i) {
            const Key& k = t.keys[i];
            std::int64_t row = 0;
            const bool on_row = frame_on_row(clock, k.frame, row);
            if (!on_row) {
                // The nearest row may lie past the frame limit (a key at the
                // limit itself): the row before it reads back.
                while (row_to_frame(clock, row) > kFrameLimit)
                    --row;
            }
            if (row < 0) {
                before_zero.add("track '" + t.name + "' key at frame " + std::to_string(k.frame) +
                                " is before row 0: not exported");
                continue;
            }
            if (row > kMaxRocketRow) {
                past_last.add("track '" + t.name + "' key at frame " + std::to_string(k.frame) +
                              " is at row " + std::to_string(row) + ", past Rocket's last row " +
                              std::to_string(kMaxRocketRow) + ": not exported");
                continue;
            }
            if (row == last_row) {
                shared.add("track '" + t.name + "' keys at frames " + std::to_string(last_frame) +
                           " and " + std::to_string(k.frame) + " land on one row " +
                           std::to_string(row) + ": only frame " + std::to_string(last_frame) +
                           " is exported");
                continue;
            }
            last_row = row, last_frame = k.frame;
            if (!on_row) {
                if (off_rows.empty())
                    first_off_row = "frame " + std::to_string(k.frame) + " at row " +
                                    std::to_string(row) + ", frame " +
                                    std::to_string(row_to_frame(clock, row));
                off_rows.push_back(k.frame);
            }
            const int type = rocket_type_of(k.interp);
            if (k.interp == Interp::hermite || k.interp == Interp::bezier)
                tangents.push_back(k.frame);
            else if (interp_of_rocket_type(t, type) != k.interp)
                changed.push_back(k.frame);
            if (!(k.tcb == Tcb{})) params.push_back(k.frame);
            bool exact = true;
            for (std::size_t d = 0; d < names.size(); ++d) {
                const std::int64_t raw = resolved ? t.resolved[i][d] : k.value[d];
                const float v = rocket_from_raw(t, raw);
                exact = exact && raw_from_rocket(t, v).raw == raw;
                out.tracks[first + d].keys.push_back({row, v, static_cast<std::uint8_t>(type)});
            }
            if (!exact) inexact.push_back(k.frame);
            out.rows = std::max(out.rows, row + 1);
        }
        for (const RepeatedNote* n : {&before_zero, &past_last, &shared})
            n->emit(out.notes);
        const std::string prefix = "track '" + t.name + "' ";
        if (off_rows.size() == 1)
            out.notes.push_back(prefix + "key at " + frame_list(off_rows) +
                                " is not on a row: exported at the nearest row (" + first_off_row +
                                ")");
        else if (!off_rows.empty())
            out.notes.push_back(prefix + "keys at " + frame_list(off_rows) +
                                " are not on a row: each exported at the nearest row (" +
                                first_off_row + ")");
        if (!tangents.empty())
            out.notes.push_back(prefix + "hermite/bezier keys at " + frame_list(tangents) +
                                ": their tangents are lost (exported as Rocket linear)");
        if (!changed.empty())
            out.notes.push_back(prefix + "keys at " + frame_list(changed) +
                                " export as Rocket linear and come back as " +
                                interp_name(t.rocket) + " (the track's rocket= kind)");
        if (!params.empty())
            out.notes.push_back(prefix + "tension/continuity/bias of the keys at " +
                                frame_list(params) + " are not in Rocket's data");
        if (!inexact.empty())
            out.notes.push_back(prefix + "values at " + frame_list(inexact) +
                                " are not exact as a float");
        if (t.before == Extrapolation::loop || t.after == Extrapolation::loop)
            out.notes.push_back(prefix + "loops; Rocket holds its first and last keys");
    }
    return out;
}

RocketImport track_from_rocket(const Track& base, std::span<const RocketTrack* const> components,
                               const Timeline& clock) {
    RocketImport out;
    out.track = base;
    const std::size_t dims = static_cast<std::size_t>(std::clamp(base.dims, 1, kMaxDims));
    std::vector<std::int64_t> rows;
    for (std::size_t d = 0; d < dims && d < components.size(); ++d)
        if (components[d] != nullptr)
            for (const RocketKey& k : components[d]->keys)
                rows.push_back(k.row);
    if (rows.empty()) return out;
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    // The dimensions' rows together may be more than a track takes (each
    // Rocket track alone is capped): the first ones, and a note.
    std::string too_many;
    if (rows.size() > static_cast<std::size_t>(kMaxKeysPerTrack)) {
        too_many = "track '" + base.name + "' has keys on " + std::to_string(rows.size()) +
                   " rows, more than the " + std::to_string(kMaxKeysPerTrack) +
                   " a track takes: rows from " +
                   std::to_string(rows[static_cast<std::size_t>(kMaxKeysPerTrack)]) +
                   " on left out";
        rows.resize(static_cast<std::size_t>(kMaxKeysPerTrack));
    }

    // The base's values where the editor has no keys for a dimension.
    Track sampled = base;
    const bool base_usable = !base.keys.empty() && try_build_track(sampled).empty();

    Track& t = out.track;
    t.keys.clear();
    t.resolved.clear();
    t.segments.clear();
    t.built = false;
    out.replaced = true;
    const std::string prefix = "track '" + base.name + "' ";
    RepeatedNote beyond, one_frame, mixed_types, clamped;
    std::int64_t last_row = 0;
    for (const std::int64_t row : rows) {
        const std::int64_t frame = row_to_frame(clock, row);
        if (frame < -kFrameLimit || frame > kFrameLimit) {
            beyond.add(prefix + "row " + std::to_string(row) + " is frame " +
                       std::to_string(frame) + ", beyond the frame limit " +
                       std::to_string(kFrameLimit) + ": key left out");
            continue;
        }
        if (!t.keys.empty() && frame == t.keys.back().frame) {
            one_frame.add(prefix + "rows " + std::to_string(last_row) + " and " +
                          std::to_string(row) + " land on one frame " + std::to_string(frame) +
                          ": row " + std::to_string(row) + " left out");
            continue;
        }
        last_row = row;
        Key key;
        key.frame = static_cast<Frame>(frame);
        key.unit = TimeUnit::rows; // written back as rNNN, as the editor shows it
        int type = -1;
        for (std::size_t d = 0; d < dims; ++d) {
            const RocketTrack* c = d < components.size() ? components[d] : nullptr;
            const RocketKey* k = c != nullptr ? key_at(*c, row) : nullptr;
            if (k != nullptr && type < 0) type = k->type;
            if (k != nullptr && k->type != type)
                mixed_types.add(prefix + "row " + std::to_string(row) + ": '" + c->name +
                                "' has key type " + std::to_string(k->type) + ", another " +
                                "dimension " + std::to_string(type) + "; using " +
                                std::to_string(type));
            if (c == nullptr || c->keys.empty()) {
                key.value[d] = base_usable ? sample(sampled, key.frame, EvalMode::spline)[d] : 0;
                continue;
            }
            const float v = k != nullptr ? k->value : static_cast<float>(rocket_value_at(*c, row));
            const RawFromRocket r = raw_from_rocket(base, v);
            if (r.clamped)
                clamped.add(
                    prefix + "row " + std::to_string(row) + ": value " + float_text(v) + " in '" +
                    c->name + "' out of range (" + real_text(base, value_lo(base)) + " .. " +
                    real_text(base, value_hi(base)) + "), clamped to " + real_text(base, r.raw));
            key.value[d] = static_cast<std::int32_t>(r.raw);
        }
        key.interp = interp_of_rocket_type(base, type);
        // The base's keys are in frame order: its key at this frame, if any.
        const auto b = std::lower_bound(base.keys.begin(), base.keys.end(), key.frame,
                                        [](const Key& k, Frame f) { return k.frame < f; });
        if (b != base.keys.end() && b->frame == key.frame && b->interp == key.interp)
            key.tcb = b->tcb;
        t.keys.push_back(key);
    }
    if (!too_many.empty()) out.notes.push_back(too_many);
    for (const RepeatedNote* n : {&beyond, &one_frame, &mixed_types, &clamped})
        n->emit(out.notes);
    if (t.keys.empty()) { // every row left out: rather the track's own keys than none
        out.notes.push_back(prefix + "has no Rocket key knot can use: it keeps its own keys");
        out.track = base;
        out.replaced = false;
        out.unusable = true;
    }
    return out;
}

RocketImportSet import_rocket(const TrackSet& known, const std::vector<RocketTrack>& rocket,
                              const Timeline& clock) {
    RocketImportSet out;
    out.set.timeline = clock;
    std::vector<bool> used(rocket.size(), false);
    // By name, the first of each: a project may hold hundreds of thousands.
    std::unordered_map<std::string_view, std::size_t> index;
    for (std::size_t i = 0; i < rocket.size(); ++i)
        index.emplace(rocket[i].name, i);
    const auto position = [&](const std::string& name) {
        const auto it = index.find(name);
        return it == index.end() ? rocket.size() : it->second;
    };
    const auto find = [&](const std::string& name) -> const RocketTrack* {
        const std::size_t i = position(name);
        if (i == rocket.size()) return nullptr;
        used[i] = true;
        return &rocket[i];
    };
    // "a.rocket:12, b.track: error: ...": where the Rocket tracks at fault were read.
    const auto error = [&](const std::vector<const RocketTrack*>& comps, const std::string& what) {
        std::vector<std::string> origins;
        for (const RocketTrack* c : comps)
            if (c != nullptr && !c->origin.empty() &&
                std::find(origins.begin(), origins.end(), c->origin) == origins.end())
                origins.push_back(c->origin);
        std::string text;
        for (const std::string& o : origins)
            text += (text.empty() ? "" : ", ") + o;
        out.errors.push_back(text + (text.empty() ? "error: " : ": error: ") + what);
    };
    const auto finish = [&](RocketImport imp, const std::vector<const RocketTrack*>& comps) {
        out.notes.insert(out.notes.end(), imp.notes.begin(), imp.notes.end());
        const std::vector<TrackIssue> issues = try_build_track(imp.track);
        if (issues.empty())
            out.set.tracks.push_back(std::move(imp.track));
        else
            error(comps, TrackError(imp.track.name, issues.front()).what());
    };
    int kept = 0;
    for (const Track& base : known.tracks) {
        if (base.orientation) { // never in a Rocket file: the known track as it is
            out.set.tracks.push_back(base);
            ++kept;
            continue;
        }
        std::vector<const RocketTrack*> comps;
        for (const std::string& n : rocket_names(base))
            comps.push_back(find(n));
        RocketImport imp = track_from_rocket(base, comps, clock);
        kept += imp.replaced || imp.unusable ? 0 : 1;
        finish(std::move(imp), comps);
    }
    if (kept > 0 && !known.tracks.empty())
        out.notes.push_back(std::to_string(kept) + " track" + (kept == 1 ? "" : "s") +
                            " with no keys in the Rocket data kept " +
                            (kept == 1 ? "its" : "their") + " own keys");
    // Rocket tracks no known track claimed: grouped per dimension suffix,
    // the first few named.
    constexpr std::size_t kLeftOutNamed = 8;
    std::size_t left_out = 0;
    for (std::size_t i = 0; i < rocket.size(); ++i) {
        if (used[i]) continue;
        std::string group;
        const int dim = dimension_suffix(rocket[i].name, group);
        std::vector<const RocketTrack*> comps;
        if (dim == 0) {
            // NAME.x .. (2 to 4 letters) or NAME.0 .. (5 to 8 digits), complete.
            const bool letters = letter_suffix(rocket[i].name);
            for (int d = 0; d < (letters ? 4 : kMaxDims); ++d) {
                const std::string n =
                    group + "." + (letters ? std::string(1, "xyzw"[d]) : std::to_string(d));
                const std::size_t at = position(n);
                if (at == rocket.size() || used[at]) break;
                comps.push_back(&rocket[at]);
            }
            const std::size_t n = comps.size();
            if (!(letters ? n >= 2 : n >= 5)) comps.clear();
        }
        if (comps.empty()) {
            comps.push_back(&rocket[i]);
            group = rocket[i].name;
        }
        for (const RocketTrack* c : comps)
            used[static_cast<std::size_t>(c - rocket.data())] = true;
        const int at = known.find(group);
        if (at < 0) {
            if (++left_out <= kLeftOutNamed)
                out.notes.push_back("Rocket track" +
                                    std::string(comps.size() == 1 ? " '" : "s of '") + group +
                                    "' left out: the demo has no track of that name");
            continue;
        }
        error(comps, "Rocket tracks of '" + group + "' do not match its dimensions (expected " +
                         std::to_string(known.tracks[static_cast<std::size_t>(at)].dims) + ")");
    }
    if (left_out > kLeftOutNamed)
        out.notes.push_back("and " + std::to_string(left_out - kLeftOutNamed) +
                            " more Rocket tracks left out: the demo has no tracks of those names");
    return out;
}

} // namespace knot
