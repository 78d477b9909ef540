#include "import_options.hpp"

#include <fmt/core.h>

namespace teleomap::cli {

void addImportOptions(CLI::App* sub, ImportFlags& f) {
  sub->add_option("--units", f.units, "Recordings: the file's length unit, m, cm, mm, in, ft, cmu, or metres per unit "
                                      "(default: detected from the bone lengths)");
  sub->add_option("--up-axis", f.up_axis, "Recordings: the world's up axis x, y, z, -x, -y, -z "
                                          "(default: detected, hips to shoulders)");
  sub->add_option("--calibration-frame", f.calibration_frame,
                  "Recordings: frame in which the operator holds the calibration pose; it fixes the forearm-roll "
                  "and wrist references (default: none, the skeleton's rest pose)");
  sub->add_option("--calibration-pose", f.calibration_pose,
                  "Recordings: tpose (arms sideways, palms down), npose (arms hanging, palms to the thighs) or a "
                  "motion CSV whose first frame holds the posture's angles (default tpose)");
}

void applyImportOptions(const ImportFlags& f, io::MotionLoadOptions& o) {
  o.units = f.units;
  o.up_axis = f.up_axis;
  o.calibration_frame = f.calibration_frame;
  o.calibration_pose = f.calibration_pose;
}

std::string describeImport(const io::ExtractionReport& r) {
  if (r.unit.empty()) return "";
  std::string out = fmt::format(
      "  skeleton: unit {} ({:.4g} m), arm {:.3f} m, up {} ({:+.3f} {:+.3f} {:+.3f}){}; gimbal frames {}, "
      "straight-elbow frames {}\n  forearm roll at a straight elbow: {}\n  wrist reference (q5..q7): {}\n",
      r.unit, r.metres_per_unit, r.arm_length, r.up_source, r.up.x(), r.up.y(), r.up.z(),
      r.mirrored ? ", left-handed axes (toes point backwards): read mirrored" : "", r.gimbal_frames,
      r.straight_elbow_frames, r.roll_reference, r.wrist_reference);
  for (const auto& w : r.warnings) out += "  warning: " + w + "\n";
  return out;
}

}  // namespace teleomap::cli
