// Track binding and sampling for the scenes: names resolved once, values
// converted from track units (Q8 positions, binary angles) to the engine's.
#include "effects/scene.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace knot::fx {

int Binder::operator()(std::string_view name) const {
    const bool listed = std::any_of(scene_.tracks.begin(), scene_.tracks.end(),
                                    [&](const TrackNeed& t) { return t.name == name; });
    const std::string full = std::string(scene_.name) + "." + std::string(name);
    const int index = tracks_.find(full);
    if (!listed || index < 0)
        throw std::logic_error("effects: scene '" + std::string(scene_.name) + "' uses track '" +
                               full + "', which its entry in the scene table does not list");
    return index;
}

TrackValue Sampler::raw(int track) const {
    return sample(tracks_.tracks[static_cast<std::size_t>(track)], frame_, mode_);
}

Vec3 Sampler::position(int track) const {
    const TrackValue v = raw(track);
    // Q8 -> Q12: exact (a multiplication by 16).
    return {v[0] * 16, v[1] * 16, v[2] * 16};
}

void Sampler::rotation(int track, ObjectTransform& object) const {
    const TrackValue v = raw(track);
    object.rx = v[0];
    object.ry = v[1];
    object.rz = v[2];
}

void CameraTracks::bind(const Binder& b) {
    pos = b("camera.pos");
    target = b("camera.target");
    zoom = b("camera.zoom");
}

Camera CameraTracks::camera(const Sampler& s) const {
    Camera c;
    c.position = s.position(pos);
    c.target = s.position(target);
    c.zoom = std::max(s.scalar(zoom), 64); // a zoom of 0.25 at least: nothing degenerate
    c.roll = roll >= 0 ? s.scalar(roll) : 0;
    return c;
}

} // namespace knot::fx
