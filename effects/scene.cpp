// Track binding and sampling for the scenes: names resolved once, values
// converted from track units (Q8 positions, binary angles) to the engine's.
#include "effects/scene.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace knot::fx {

int Binder::operator()(std::string_view name) const {
    const int index = tracks_.find(name);
    if (index < 0)
        throw std::logic_error("effects: a scene uses track '" + std::string(name) +
                               "', which demo_requirements() does not list");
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

void CameraTracks::bind(const Binder& b, std::string_view scene) {
    const std::string s(scene);
    pos = b(s + ".camera.pos");
    target = b(s + ".camera.target");
    zoom = b(s + ".camera.zoom");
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
