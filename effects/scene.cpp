// Track binding and sampling for the scenes: names resolved once, values
// converted from each track's own q to the engine format of its unit.
#include "effects/scene.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace knot::fx {

int engine_q(Unit unit) {
    switch (unit) {
    case Unit::angle:
        return 0;
    case Unit::world:
        return kPosShift;
    case Unit::factor:
        return kFactorShift;
    case Unit::fraction:
        return kPosShift;
    case Unit::pixels:
    case Unit::hertz:
        return 0;
    case Unit::orientation:
        return kQuatShift;
    }
    return 0;
}

TrackRef Binder::operator()(std::string_view name) const {
    const auto need = std::find_if(needs_.begin(), needs_.end(),
                                   [&](const TrackNeed& t) { return t.name == name; });
    const std::string full =
        prefix_.empty() ? std::string(name) : std::string(prefix_) + "." + std::string(name);
    const int index = tracks_.find(full);
    if (need == needs_.end() || index < 0)
        throw std::logic_error("effects: scene '" + std::string(prefix_) + "' uses track '" + full +
                               "', which its entry in the scene table does not list");
    const Track& t = tracks_.tracks[static_cast<std::size_t>(index)];
    return {index, t.angle ? 0 : t.q, engine_q(need->unit)};
}

Texture Binder::texture(std::string_view name, Texture made) const {
    const std::string full = std::string(prefix_) + "." + std::string(name);
    const bool listed = texture_needs_ != nullptr &&
                        std::any_of(texture_needs_->begin(), texture_needs_->end(),
                                    [&](const TextureNeed& t) { return t.name == name; });
    if (!listed)
        throw std::logic_error("effects: scene '" + std::string(prefix_) + "' uses texture '" +
                               full + "', which its entry in the scene table does not list");
    const auto user = textures_->find(full);
    return user == textures_->end() ? std::move(made) : user->second;
}

TrackValue Sampler::value(TrackRef track) const {
    TrackValue v = sample(tracks_.tracks[static_cast<std::size_t>(track.index)], frame_, mode_);
    if (track.q != track.engine_q)
        for (std::int32_t& x : v)
            x = requantize(x, track.q, track.engine_q);
    return v;
}

Vec3 Sampler::position(TrackRef track) const {
    const TrackValue v = value(track);
    return {v[0], v[1], v[2]};
}

void Sampler::rotation(TrackRef track, ObjectTransform& object) const {
    const TrackValue v = value(track);
    if (tracks_.tracks[static_cast<std::size_t>(track.index)].orientation) {
        object.oriented = true; // the quaternion goes straight to the matrix
        object.orientation = {v[0], v[1], v[2], v[3]};
        return;
    }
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
    c.roll = roll.index >= 0 ? s.scalar(roll) : 0;
    return c;
}

} // namespace knot::fx
