// The default demo, parsed and bound once for all effects tests, plus small
// framebuffer helpers.
#pragma once

#include "effects/demo.hpp"
#include "splines/track_file.hpp"

#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

namespace knot::test {

inline const TrackSet& default_tracks() {
    static const TrackSet set = [] {
        const std::vector<TrackSpec> schema = demo_schema();
        ParsedTracks parsed = parse_track_file(default_tracks_text(), kDefaultTracksName, &schema);
        if (!parsed.ok()) throw std::runtime_error(parsed.diagnostics.front().text());
        return parsed.set;
    }();
    return set;
}

inline const Demo& default_demo() {
    static const DemoPtr demo = make_demo(default_tracks());
    return *demo;
}

inline std::unique_ptr<Framebuffer> render(Frame frame, EvalMode mode, bool falcon = false) {
    auto fb = std::make_unique<Framebuffer>();
    render_frame(default_demo(), frame, RenderOptions{mode, falcon}, *fb);
    return fb;
}

inline std::size_t distinct_colors(const Framebuffer& fb) {
    return std::set<Pixel>(fb.color.begin(), fb.color.end()).size();
}

inline int differing_pixels(const Framebuffer& a, const Framebuffer& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i)
        n += a.color[i] != b.color[i];
    return n;
}

} // namespace knot::test
