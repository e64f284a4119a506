// libFuzzer entry point: arbitrary bytes as what a Rocket editor sends after
// its greeting, arriving in pieces of 1..64 bytes (the data's first byte says
// how long). Every whole command is applied or refused with the connection
// dropped, and every knot track the editor changed rebuilds or keeps its last
// good keys; the playing tracks must stay sampleable in both modes.
#include "splines/track_file.hpp"
#include "tools/rocket_client.hpp"
#include "tools/rocket_live.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

namespace {

using knot::cli::RocketTransport;

// The editor's side: its greeting, then the fuzzer's bytes a piece at a time.
struct FuzzEditor : RocketTransport {
    std::span<const std::uint8_t> data;
    std::size_t at = 0, piece = 1;
    bool greeted = false, closed = false;

    bool open(std::string&) override {
        closed = false;
        return true;
    }
    State poll(std::string&) override { return closed ? State::closed : State::open; }
    bool receive(std::vector<std::uint8_t>& into, std::string&) override {
        if (!greeted) {
            greeted = true;
            into.insert(into.end(), knot::rocket::kServerGreeting.begin(),
                        knot::rocket::kServerGreeting.end());
            return true;
        }
        const std::size_t n = std::min(piece, data.size() - at);
        into.insert(into.end(), data.begin() + static_cast<std::ptrdiff_t>(at),
                    data.begin() + static_cast<std::ptrdiff_t>(at + n));
        at += n;
        return true;
    }
    bool send(std::span<const std::uint8_t>, std::string&) override { return true; }
    void close() override { closed = true; }
};

// Every kind of track Rocket reaches: plain in two Q formats, a vector, angles
// (shortest), each Rocket kind; and an orientation track, which it does not.
const char* const kTracks = R"(track zoom dims=1 q=8 interp=catmull-rom rocket=catmull-rom
  0      2.0
  3s     4.0
  400    2.0
track pos dims=3 q=4 interp=tcb rocket=tcb after=loop
  0      0 0 -100
  100    40 10 -60    tension=0.5
  300    0 0 -100
track spin dims=2 angle interp=auto-clamped shortest
  0      0     0
  150    150   270
track fade dims=1 q=12 interp=linear rocket=linear
  0      0      step
  75     1
track turn orientation
  0      0 0 0
  100    90 0 0
)";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const knot::TrackSet base = [] {
        const knot::ParsedTracks p = knot::parse_track_file(kTracks, "fuzz.tracks");
        if (!p.ok()) std::abort();
        return p.set;
    }();
    if (size == 0) return 0;
    FuzzEditor editor;
    editor.piece = 1 + data[0] % 64;
    editor.data = {data + 1, size - 1};
    knot::cli::RocketLive live(base, base.timeline);
    knot::cli::RocketClient client(editor, {}, live.names());
    knot::TrackSet playing = base;
    long long now = 0;
    // Enough updates for every piece; a dropped connection ends the run.
    const std::size_t updates = 4 + (size / editor.piece) + 1;
    for (std::size_t i = 0; i < updates; ++i, now += 20) {
        const knot::cli::RocketEvents ev = client.update(now);
        if (!ev.changed.empty()) {
            const knot::cli::RocketApplied a = live.apply(client.tracks(), ev.changed, playing);
            for (std::size_t k : a.replaced) {
                const knot::Track& t = playing.tracks[k];
                if (!t.built) std::abort();
                for (knot::Frame f : {-5, 0, 1, 77, 1000, 100000})
                    for (knot::EvalMode m : {knot::EvalMode::spline, knot::EvalMode::linear})
                        (void)knot::sample(t, f, m);
            }
        }
        if (ev.error) break;
    }
    return 0;
}
