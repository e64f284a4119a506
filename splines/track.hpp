// Keyframe tracks: one value (1..kMaxDims dimensions) over the demo's frames,
// keys with a per-key interpolation, built once into fixed-point segments and
// sampled at integer frames. rocket's track.c in spirit, with more key kinds.
#pragma once

#include "splines/fixed.hpp"
#include "splines/interp.hpp"
#include "splines/quat.hpp"
#include "splines/segment.hpp"
#include "splines/timeline.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace knot {

// Interp, the kinds of keys, and their table: splines/interp.hpp.

// spline: every key's own interpolation. linear: every segment that is not
// a hold (step) is a straight line through the same keys (step stays step: it
// has no line to become). Both give identical values at key frames.
enum class EvalMode : std::uint8_t { spline, linear };

// Before the first key / after the last key.
enum class Extrapolation : std::uint8_t { hold, loop };

// Kochanek-Bartels parameters in Q12 (4096 = 1.0), each in -4096..4096.
inline constexpr int kTcbShift = 12;
inline constexpr std::int32_t kTcbOne = std::int32_t{1} << kTcbShift;
struct Tcb {
    std::int32_t tension = 0;
    std::int32_t continuity = 0;
    std::int32_t bias = 0;
    friend bool operator==(const Tcb&, const Tcb&) = default;
};

// One value per dimension, raw (Q format of the track, or binary angle units).
using TrackValue = std::array<std::int32_t, kMaxDims>;

// Key frames are limited so that every tangent computation fits int64
// (frame differences up to 2^26 times 2^36-sized numerators).
inline constexpr Frame kFrameLimit = Frame{1} << 25;
// Unwrapped angle keys: 16384 turns either way is more than any demo spins.
inline constexpr std::int32_t kAngleLimit = std::int32_t{1} << 30;
// Sanity caps for untrusted input (a track file is edited by hand).
inline constexpr int kMaxKeysPerTrack = 65536;

// How a key of an orientation track is written (docs/tracks.md): its numbers
// are kept in Key::value as written, and become a quaternion when built.
enum class KeyForm : std::uint8_t {
    value,     // the values of a plain or angle track
    euler,     // yaw pitch roll, binary angle units
    axis_angle // axis x y z (Q14, any length but zero), angle in binary units
};

struct Key {
    Frame frame = 0;
    TrackValue value{};
    Interp interp = Interp::linear; // towards the next key
    // KeyNumbers::tangents (hermite): tangent_out is g0 leaving this key,
    // tangent_in is g1 arriving at the next key, both in value units per whole
    // segment (the article's rows). KeyNumbers::handles (bezier): tangent_out
    // is handle P1 minus this key's value, tangent_in is handle P2 minus the
    // next key's value. Ignored for kinds that take no numbers.
    TrackValue tangent_out{};
    TrackValue tangent_in{};
    // Used by tcb segments on both sides of this key (so a last key that only
    // receives a tcb segment may carry them too).
    Tcb tcb{};
    // Orientation tracks only: the form of the key, and whether the segment
    // leaving it goes the long way round (more than half a turn).
    KeyForm form = KeyForm::value;
    bool long_way = false;
    // Where the key came from in a track file (0 when built in code) and the
    // unit its time was written in; not part of the key's definition.
    int line = 0;
    int column = 0;
    TimeUnit unit = TimeUnit::frames;
};

struct Track {
    std::string name;
    int dims = 1;
    int q = 0;             // fractional bits of plain values, 0..15 (0 for angle tracks)
    bool angle = false;    // binary angle units, 65536 per turn, unwrapped int32 keys
    bool shortest = false; // angle only: each key becomes its equivalent nearest the previous
    // A rotation: dims=4 and q=14 (the Q14 quaternion w x y z), keys of form
    // euler or axis_angle; slerp in linear mode, squad in spline mode.
    bool orientation = false;
    Extrapolation before = Extrapolation::hold;
    Extrapolation after = Extrapolation::hold;
    Interp default_interp = Interp::linear; // what keys in a file get when they name none
    // What a Rocket editor's `linear` key becomes in knot (splines/rocket_map.hpp):
    // linear, catmull_rom, auto_clamped or tcb (see rocket_kind_allowed).
    Interp rocket = Interp::auto_clamped;
    std::vector<Key> keys;

    // Filled by build_track: the key values actually used (after "shortest"),
    // and one segment per pair of neighbouring keys. Plain tracks keep their
    // segments absolute (the int16 limit is the values' own); angle tracks keep
    // them relative to their first key, so only a segment's span is 16-bit.
    // Orientation tracks: resolved holds the key quaternions (normalised, each
    // in the hemisphere of the previous), and arcs one SquadSegment per pair.
    std::vector<TrackValue> resolved;
    std::vector<Segment> segments;
    std::vector<SquadSegment> arcs;
    bool built = false;
};

// One problem found while building a track: which key (-1: the whole track)
// and, when the key came from a file, where.
struct TrackIssue {
    std::string message;
    std::string expected;
    int key = -1;
    int line = 0;
    int column = 0;
};

class TrackError : public std::runtime_error {
  public:
    TrackError(const std::string& track, const TrackIssue& issue);
    TrackIssue issue;
};

// Validates the keys, computes automatic tangents and builds every segment.
// Returns every problem found (empty: the track is built and can be sampled).
std::vector<TrackIssue> try_build_track(Track& track);
// The same, throwing TrackError for the first problem.
void build_track(Track& track);

// Where a frame falls: the segment's first key and the frame within the keys
// (after hold or loop). `outside` is true when hold clamped the frame.
struct Location {
    std::size_t key = 0;
    std::int64_t frame = 0;
    bool outside = false;
};
Location locate(const Track& track, Frame frame); // the track has keys

// The value at a frame (dims values written to out), raw int32. Outside the
// keys: hold or loop (a loop repeats frames first..last; the last key's frame
// itself still gives the last key's value). An unbuilt or empty track gives 0.
// Between keys f0 and f1 a line segment (and every segment in linear mode) is
// p0 + (p1 - p0)(f - f0)/(f1 - f0) rounded once, halves up (within 0.5 LSB of
// the line); a curve is evaluated precisely at t = round(2^15 (f - f0)/(f1 - f0)),
// within 1/65536 of the true tau.
void sample(const Track& track, Frame frame, EvalMode mode, std::int32_t* out);
TrackValue sample(const Track& track, Frame frame, EvalMode mode);

// The values at frames first, first + 1, ..., first + count - 1 (all of them
// Frames): out[k] is sample(track, first + k, mode). The curve evaluations go
// to eval_precise_batch kSampleBatch frames at a time, so the dimension count
// is dispatched on once per batch, not once per frame.
inline constexpr std::size_t kSampleBatch = 64;
void sample_frames(const Track& track, Frame first, std::size_t count, EvalMode mode,
                   TrackValue* out);

// The exact first derivative of the curve (raw units per frame, as a double:
// it is drawn, never rendered), leaving `frame` towards the next key; 0 while
// holding. It has no rounding steps, so the linear path's jumps at keys are
// the only discontinuities a plot of it shows.
void sample_derivative(const Track& track, Frame frame, EvalMode mode, double* out);

// raw / 2^q for plain tracks; turns (raw / 65536) for angle tracks.
double to_real(const Track& track, std::int32_t raw);

// The definition of two tracks (name, header, keys) is the same; built state
// and file positions are ignored, and so are the fields a key's kind does not
// use (tangents of a non-hermite/bezier key).
bool same_definition(const Track& a, const Track& b);

// The kinds a track's rocket= attribute may name: linear and the automatic ones.
bool rocket_kind_allowed(Interp interp);

struct TrackSet {
    std::vector<Track> tracks;
    // The file's `timeline` line (or the defaults): how beats and rows map to
    // frames, for key times, the player's HUD and Rocket.
    Timeline timeline;
    // The index of the named track or -1. Effects resolve indices once.
    int find(std::string_view name) const;
};

// Every track at one frame: out[i] is tracks[i]'s value (out is resized).
void sample_all(const TrackSet& set, Frame frame, EvalMode mode, std::vector<TrackValue>& out);

} // namespace knot
