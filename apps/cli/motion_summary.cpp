#include "motion_summary.hpp"

#include <fmt/core.h>

#include <cmath>

#include "teleomap/human/human_arm.hpp"

namespace teleomap::cli {

std::string summarizeMotion(const human::MotionClip& clip, double stature, bool degrees) {
  const kinematics::Model model = human::loadHumanArm(stature);
  const Eigen::VectorXd lo = model.lowerLimits(), hi = model.upperLimits();
  const double f = degrees ? 180.0 / M_PI : 1.0;
  const char* unit = degrees ? "deg" : "rad";
  std::string out = fmt::format("{}: {} frames, {:.3f} Hz, {:.3f} s ({})\n", clip.name, clip.size(), clip.rate,
                                clip.duration(), clip.source);
  int outside_any = 0;
  std::vector<int> outside(7, 0);
  for (const auto& q : clip.q) {
    bool any = false;
    for (int k = 0; k < 7; ++k) {
      if (q[k] < lo[k] || q[k] > hi[k]) {
        ++outside[static_cast<size_t>(k)];
        any = true;
      }
    }
    outside_any += any;
  }
  out += fmt::format("  {:<3} {:<15} {:>9} {:>9}   {:>9} {:>9}  {}\n", "q", "joint", "min", "max", "limit lo",
                     "limit hi", "frames outside");
  for (int k = 0; k < 7; ++k) {
    double mn = INFINITY, mx = -INFINITY;
    for (const auto& q : clip.q) {
      mn = std::min(mn, q[k]);
      mx = std::max(mx, q[k]);
    }
    out += fmt::format("  q{:<2} {:<15} {:>9.3f} {:>9.3f}   {:>9.3f} {:>9.3f}  {}\n", k + 1, human::kJointNames[k],
                       mn * f, mx * f, lo[k] * f, hi[k] * f, outside[static_cast<size_t>(k)]);
  }
  out += fmt::format("  angles in {}; {} of {} frames outside the habitual workspace (for now: the human model's "
                     "joint limits)\n", unit, outside_any, clip.size());
  return out;
}

}  // namespace teleomap::cli
