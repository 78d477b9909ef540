#pragma once
// One entry point for every motion source: built-in synthetic motions by name, recordings
// (.bvh via our own parser, .fbx/.dae/... via Assimp) and angle tables (.csv).
#include <array>
#include <string>
#include <vector>

#include "teleomap/human/motion_clip.hpp"

namespace teleomap::human {

struct MotionLoadOptions {
  double frame_rate_override = 0;  // [Hz], 0 = from the file
  bool left_arm = false;           // mirror a left arm onto the right-arm model
  /// The four skeleton joints: shoulder (clavicle), upper arm, forearm, hand; empty = detect
  /// (CMU RightShoulder/RightArm/RightForeArm/RightHand, Mixamo mixamorig:Right*, *_R / *_L
  /// UpperArm/LowerArm/Hand, rshldr/rforearm/rhand ...). With left_arm the left-side names.
  std::array<std::string, 4> joint_names{};
  double stature = 1.70;  // [m] operator stature: the model's segment lengths for reference_hand
  bool degrees = false;   // CSV only: values in degrees when the header does not say (it should)
};

/// Built-in motion names (the synthetic motions and data/motions/*.{bvh,csv}), sorted.
std::vector<std::string> builtinMotionNames();

/// Load a motion from a built-in name or a file. Throws InputError naming the file and the line
/// or frame for anything unusable (see docs/motion-sources.md).
MotionClip loadMotion(const std::string& name_or_path, const MotionLoadOptions& options = {});

/// Check a clip: at least one frame, finite values, time[0] = 0 and strictly increasing, sizes
/// consistent. Throws InputError naming `where` and the frame.
void validateMotionClip(const MotionClip& clip, const std::string& where);

}  // namespace teleomap::human
