// The SDL2 player behind `knot play` (tools/player_sdl.cpp, the only file
// that includes SDL; built with KNOT_BUILD_PLAYER).
#pragma once

#include "effects/demo.hpp"

#include <string>
#include <vector>

namespace knot::cli {

struct PlayArgs {
    std::string interp = "spline";
    bool falcon = false;
    int scale = 3;
    std::string tracks;
    std::string shots;    // where S saves screenshots; empty: out/screenshots
    std::string rocket;   // [HOST:]PORT of a Rocket editor to follow; empty: none
    std::string music;    // --music FILE; empty: the demo's own synth (tools/soundtrack.hpp)
    long long frames = 0; // > 0: quit after showing this many frames (smoke tests)
    std::vector<std::string> texture_specs; // --texture NAME=FILE.png, as given
    UserTextures textures;                  // loaded from them before the window opens
};

// Returns the exit status; throws std::runtime_error when there is no display.
int run_player(const PlayArgs& args);

} // namespace knot::cli
