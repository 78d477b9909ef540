#pragma once
// A recording's skeleton in the model's shoulder frame, to be drawn over the model arm that the
// decomposed angles drive: if the import is right, the two arms point the same way.
#include "teleomap/human/motion_clip.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace teleomap::io {

/// Fill clip.skeleton / skeleton_names (one entry per frame of `anim`) with the joints the import
/// read (torso, clavicle, upper arm, forearm, hand, hand end, thumb and index tips when present,
/// the other upper arm), in the torso frame of `rep` (x forward, y left, z up; mirrored for a
/// left arm like the angles), relative to the upper-arm joint, scaled by the model's arm length
/// (at options.stature) over the skeleton's (frame 0). Nothing here feeds the angles.
void attachSkeletonPoints(const SkeletonAnimation& anim, const ExtractionReport& rep, const MotionLoadOptions& options,
                          int thumb_tip, int index_tip, human::MotionClip& clip);

}  // namespace teleomap::io
