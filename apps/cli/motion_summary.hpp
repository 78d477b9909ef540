#pragma once
// The short summary `teleomap motion` and `teleomap convert` print for a clip.
#include <string>

#include "teleomap/human/motion_clip.hpp"

namespace teleomap::cli {

/// Frames, rate, duration, range of each angle, and frames outside the human model's joint
/// limits (the habitual workspace of the mapping is defined elsewhere; the limits stand in).
std::string summarizeMotion(const human::MotionClip& clip, double stature, bool degrees);

}  // namespace teleomap::cli
