// The player's side of live editing: editor events become PlayerState
// changes through the same clock seam as the keyboard's seeks and pauses.
#include "tools/rocket_player.hpp"

#include <algorithm>
#include <cstdio>

namespace knot::cli {

namespace {

void push_tracks(PlayerState& s, const RocketApplied& a, long long now_ms) {
    for (std::size_t k : a.replaced) {
        set_demo_track(*s.loaded.demo, s.loaded.tracks.tracks[k]);
        s.dirty = true;
    }
    if (!a.replaced.empty()) remake_sound(s, now_ms); // a music.* track may be among them
    for (const std::string& m : a.messages) {
        post(s, m, a.error, now_ms);
        std::fprintf(stderr, "knot play: %s\n", m.c_str());
    }
}

void post_events(PlayerState& s, const RocketEvents& ev, long long now_ms) {
    for (const std::string& m : ev.messages) {
        post(s, m, ev.error, now_ms);
        std::fprintf(stderr, "knot play: %s\n", m.c_str());
    }
}

} // namespace

RocketSession::RocketSession(const PlayerState& s, const RocketAddress& address,
                             std::unique_ptr<RocketTransport> t)
    : transport(std::move(t)), live(s.loaded.tracks, s.loaded.tracks.timeline),
      client(*transport, address, live.names()), demo_seen(s.loaded.demo.get()) {}

std::string rocket_save_path(const PlayerState& s) {
    return s.args.tracks.empty() ? std::string(kRocketSaveName) : s.args.tracks;
}

void rocket_update(PlayerState& s, RocketSession& r, ClockSource& clock, long long now_ms) {
    // A reload replaced the tracks: they are the new base for the editor's keys.
    if (s.loaded.demo.get() != r.demo_seen) {
        r.demo_seen = s.loaded.demo.get();
        const TrackSet file = s.loaded.tracks;
        push_tracks(s, r.live.rebase(file, r.client.tracks(), s.loaded.tracks), now_ms);
    }
    RocketEvents ev = r.client.update(now_ms);
    post_events(s, ev, now_ms);
    push_tracks(s, r.live.apply(r.client.tracks(), ev.changed, s.loaded.tracks), now_ms);
    if (ev.paused && *ev.paused != s.paused) {
        s.paused = *ev.paused;
        clock.pause_changed(s.paused);
        s.dirty = true;
    }
    if (ev.seek_row) {
        const std::int64_t f = row_to_frame(r.live.clock(), *ev.seek_row);
        s.frame = static_cast<Frame>(std::clamp<std::int64_t>(f, 0, s.frame_count - 1));
        clock.seeked(s.frame);
        s.dirty = true;
    }
    if (ev.save) {
        const std::string path = rocket_save_path(s);
        try {
            const std::string note = save_rocket_tracks(s.loaded.tracks, path);
            post(s, note, false, now_ms);
            std::printf("knot play: %s\n", note.c_str());
            std::fflush(stdout);
        } catch (const std::exception& e) {
            post(s, std::string("rocket: SAVE_TRACKS failed: ") + e.what(), true, now_ms);
            std::fprintf(stderr, "knot play: rocket: SAVE_TRACKS failed: %s\n", e.what());
        }
    }
    const std::int64_t row = frame_to_row(r.live.clock(), s.frame);
    if (!s.paused) {
        RocketEvents sent;
        r.client.playing_row(static_cast<std::uint32_t>(std::max<std::int64_t>(row, 0)), now_ms,
                             sent);
        post_events(s, sent, now_ms);
    }
    // Two short lines: the HUD is 39 characters wide, and one line with the
    // address lost the state and the row off its right edge.
    std::vector<std::string> hud = {"rocket: " + r.client.state(),
                                    "rocket row " + std::to_string(row) + " (" +
                                        r.client.address().text() + ")"};
    if (hud != r.hud) {
        r.hud = hud;
        s.hud_extra = std::move(hud);
        if (s.hud) s.dirty = true;
    }
}

} // namespace knot::cli
