#include "teleomap/io/mocap_import.hpp"

#include <algorithm>
#include <filesystem>

#include "teleomap/core/error.hpp"
#include "teleomap/io/grasp_aperture.hpp"
#include "teleomap/io/skeleton_overlay.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace teleomap::io {

human::MotionClip loadMocapMotion(const std::string& path, const io::MotionLoadOptions& options,
                                  ExtractionReport* report) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const SkeletonAnimation anim = ext == ".bvh" ? readBvhFile(path) : readWithAssimp(path);
  ExtractionReport local;
  ExtractionReport& rep = report ? *report : local;
  human::MotionClip clip = extractArmMotion(anim, options, &rep);
  // The grasp aperture from the same skeleton's thumb and index, when it has them.
  const GraspAperture g = graspAperture(anim, rep.joints[3], {options.grip_closed_deg, options.grip_open_deg});
  if (g.aperture.size() == clip.size()) {
    clip.grip = g.aperture;
    clip.grip_source = g.source;
  } else {
    clip.grip_source = "none: " + g.missing;
    rep.warnings.push_back("no grasp aperture (" + g.missing + "): the gripper holds; give one in the "
                           "operator datagram (\"grip\") or a grip column in a motion CSV");
  }
  attachSkeletonPoints(anim, rep, options, g.thumb_tip, g.index_tip, clip);
  return clip;
}

}  // namespace teleomap::io
