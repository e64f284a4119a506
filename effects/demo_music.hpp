// The demo's soundtrack: the built-in score (effects/demo.score) laid over the
// running order, one section per scene, and a renderer bound to the demo's
// tracks (the music.* tracks drive filter sweeps, pulse width and volume).
#pragma once

#include "effects/demo.hpp"
#include "engine/synth.hpp"

#include <string_view>
#include <vector>

namespace knot {

std::string_view default_score_text();
inline constexpr const char* kDefaultScoreName = "<built-in demo.score>";

// The scenes of the running order as the synth's spans.
std::vector<synth::SongSpan> demo_song_spans();

// The built-in score compiled over demo_song_spans(), built once. Throws
// std::runtime_error with the first FILE:LINE:COL error if it does not parse.
const synth::Song& demo_song();

// A renderer of the demo's soundtrack driven by the demo's own tracks.
synth::Renderer make_demo_music(const Demo& demo, EvalMode mode);

} // namespace knot
