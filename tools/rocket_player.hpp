// `knot play --rocket [HOST:]PORT`: the player following a Rocket editor.
// Once a loop the session reads the editor (tools/rocket_client.hpp), puts
// the editor's keys into the playing tracks and the demo, seeks and pauses
// where the editor says, tells the editor knot's row while playing, saves the
// tracks on SAVE_TRACKS and keeps the HUD's connection lines. Pure apart from
// the transport and the saved file, so tests drive it without a window.
#pragma once

#include "tools/player_state.hpp"
#include "tools/rocket_client.hpp"
#include "tools/rocket_live.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace knot::cli {

// Where SAVE_TRACKS writes when play has no --tracks file.
inline constexpr const char* kRocketSaveName = "knot.tracks";

struct RocketSession {
    RocketSession(const PlayerState& s, const RocketAddress& address,
                  std::unique_ptr<RocketTransport> transport);

    std::unique_ptr<RocketTransport> transport;
    RocketLive live;
    RocketClient client;
    const Demo* demo_seen = nullptr; // the player's demo: a new one means a reload
    std::vector<std::string> hud;    // the HUD lines last shown
};

// Once a loop, after advance(): everything the editor sent since the last call.
void rocket_update(PlayerState& s, RocketSession& r, ClockSource& clock, long long now_ms);

// The file SAVE_TRACKS writes: --tracks, or knot.tracks in the working directory.
std::string rocket_save_path(const PlayerState& s);

} // namespace knot::cli
