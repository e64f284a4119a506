// The demo's soundtrack (see demo_music.hpp).
#include "effects/demo_music.hpp"

#include <stdexcept>

namespace knot {

std::vector<synth::SongSpan> demo_song_spans() {
    std::vector<synth::SongSpan> spans;
    for (const SceneInfo& s : demo_scenes())
        spans.push_back({s.name, s.first, s.last});
    return spans;
}

const synth::Song& demo_song() {
    static const synth::Song song = [] {
        const synth::ParsedScore parsed =
            synth::parse_score(default_score_text(), kDefaultScoreName);
        if (!parsed.ok()) throw std::runtime_error(parsed.diagnostics.front().text());
        return synth::compile_song(parsed.score, demo_song_spans());
    }();
    return song;
}

synth::Renderer make_demo_music(const Demo& demo, EvalMode mode) {
    return synth::Renderer(demo_song(), &demo_tracks(demo), mode, kDefaultScoreName);
}

} // namespace knot
