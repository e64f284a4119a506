// Orientation tracks: keys written as Euler angles or axis and angle become
// unit Q14 quaternions once, when the track is built; linear mode slerps
// between neighbouring keys, spline mode runs squad through them with
// Catmull-Rom / Kochanek-Bartels tangents taken in log space.
#pragma once

#include "splines/quat.hpp"
#include "splines/track.hpp"

#include <array>
#include <string>
#include <vector>

namespace knot {

// An orientation track carries the quaternion w x y z in Q14.
inline constexpr int kOrientationDims = 4;
inline constexpr int kOrientationQ = kQuatShift;
// Axis components are Q14 numbers within +-1000 (any length but zero);
// every angle (Euler or axis-angle) lies within +-360 degrees.
inline constexpr std::int64_t kAxisOne = 16384;
inline constexpr std::int64_t kAxisLimit = 1000 * kAxisOne;
inline constexpr std::int64_t kOrientationAngleLimit = kAngleTurn;

// An empty orientation track (the header of "track NAME orientation").
Track make_orientation_track(std::string name);
// A key of Euler form: yaw pitch roll in binary angle units.
Key make_euler_key(Frame frame, std::int32_t yaw, std::int32_t pitch, std::int32_t roll,
                   Interp interp = Interp::linear);

// How many numbers a key of this form has (euler 3, axis_angle 4).
int orientation_numbers(KeyForm form);

// What is wrong with an orientation key's numbers (an empty message: nothing).
struct KeyProblem {
    int number = -1; // which of the key's numbers, 0-based (-1: the key as a whole)
    std::string message, expected;
};
KeyProblem orientation_key_problem(const Key& key);

// The unit quaternion of a valid key as written (before any hemisphere flip).
WideQuat key_quaternion(const Key& key);

// The interpolation kinds an orientation key may have, read from the kind
// table: a hold shape (step), a line shape (linear: slerp in both modes), and
// the catmull-rom and tcb tangent rules (squad in spline mode, with those
// rules applied in log space). orientation_interp_list() names them.
bool orientation_interp(Interp interp);
bool squad_kind(Interp interp);
std::string orientation_interp_list();

// Called by try_build_track for orientation tracks after the checks common
// to every track (frames, tcb parameters): keys to quaternions, hemispheres,
// tangents, one SquadSegment per pair of keys.
std::vector<TrackIssue> build_orientation(Track& track);

// The sample at a located frame: w x y z in Q14, |q| within 1 +- 2^-12.
void sample_orientation(const Track& track, const Location& at, EvalMode mode, std::int32_t* out);
// The same before the final rounding to Q14 (unit, Q30).
WideQuat sample_orientation_wide(const Track& track, Frame frame, EvalMode mode);

// The turn from frame to frame + 1 as a rotation vector in the body frame,
// in degrees (its length is the angular speed in degrees per frame), from
// the Q30 samples, so without Q14 steps. For plots, never for pixels.
std::array<double, 3> angular_velocity(const Track& track, Frame frame, EvalMode mode);

} // namespace knot
